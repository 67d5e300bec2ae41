#include "seiche/parallel/partition.hpp"

#include <stdexcept>
#include <string>

#ifdef SEICHE_WITH_MPI
#include <mpi.h>
#include <zoltan.h>
#endif

namespace seiche::parallel {

#ifdef SEICHE_WITH_MPI

struct Partition::Impl {
  Zoltan_Struct* zz = nullptr;
  int dim = 2;
  // The points of the present balance() call, read by Zoltan's query functions.
  const std::vector<double>* xyz = nullptr;
  const std::vector<unsigned>* ids = nullptr;
  const std::vector<float>* weight = nullptr;

  static int num_obj(void* d, int* ierr) {
    *ierr = ZOLTAN_OK;
    return static_cast<int>(static_cast<Impl*>(d)->ids->size());
  }
  static void obj_list(void* d, int, int, ZOLTAN_ID_PTR gid, ZOLTAN_ID_PTR lid, int wdim, float* w, int* ierr) {
    const Impl& s = *static_cast<Impl*>(d);
    for (std::size_t i = 0; i < s.ids->size(); ++i) {
      gid[i] = static_cast<ZOLTAN_ID_TYPE>((*s.ids)[i]);
      lid[i] = static_cast<ZOLTAN_ID_TYPE>(i);
      if (wdim == 1) w[i] = (*s.weight)[i];
    }
    *ierr = ZOLTAN_OK;
  }
  static int num_geom(void* d, int* ierr) {
    *ierr = ZOLTAN_OK;
    return static_cast<Impl*>(d)->dim;
  }
  static void geom_multi(void* d, int, int, int n, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR lid, int ndim, double* out, int* ierr) {
    const Impl& s = *static_cast<Impl*>(d);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < ndim; ++k)
        out[i * ndim + k] = (*s.xyz)[static_cast<std::size_t>(lid[i]) * static_cast<std::size_t>(s.dim) + static_cast<std::size_t>(k)];
    *ierr = ZOLTAN_OK;
  }
};

Partition::Partition(const Comm& comm, int dim) : impl_(std::make_unique<Impl>()), comm_(comm), dim_(dim) {
  impl_->dim = dim;
  if (!comm_.distributed()) return;
  float version = 0;
  static bool initialised = false;
  if (!initialised) {
    if (Zoltan_Initialize(0, nullptr, &version) != ZOLTAN_OK) throw std::runtime_error("Zoltan_Initialize failed");
    initialised = true;
  }
  impl_->zz = Zoltan_Create(MPI_COMM_WORLD);
  Zoltan_Struct* zz = impl_->zz;
  Zoltan_Set_Param(zz, "DEBUG_LEVEL", "0");
  Zoltan_Set_Param(zz, "LB_METHOD", "RCB");
  Zoltan_Set_Param(zz, "KEEP_CUTS", "1");          // point and box assignment afterwards
  Zoltan_Set_Param(zz, "RETURN_LISTS", "NONE");    // particles move by point assignment, not by lists
  Zoltan_Set_Param(zz, "OBJ_WEIGHT_DIM", "1");
  Zoltan_Set_Param(zz, "NUM_GID_ENTRIES", "1");
  Zoltan_Set_Param(zz, "NUM_LID_ENTRIES", "1");
  Zoltan_Set_Param(zz, "IMBALANCE_TOL", "1.02");
  Zoltan_Set_Param(zz, "RCB_RECTILINEAR_BLOCKS", "1");  // a particle's cell is not split between parts
  Zoltan_Set_Num_Obj_Fn(zz, &Impl::num_obj, impl_.get());
  Zoltan_Set_Obj_List_Fn(zz, &Impl::obj_list, impl_.get());
  Zoltan_Set_Num_Geom_Fn(zz, &Impl::num_geom, impl_.get());
  Zoltan_Set_Geom_Multi_Fn(zz, &Impl::geom_multi, impl_.get());
}

Partition::~Partition() {
  if (impl_ && impl_->zz) Zoltan_Destroy(&impl_->zz);
}

void Partition::balance(const std::vector<double>& xyz, const std::vector<unsigned>& ids, const std::vector<float>& weight) {
  ++balances_;
  if (!impl_->zz) return;
  impl_->xyz = &xyz;
  impl_->ids = &ids;
  impl_->weight = &weight;
  int changes = 0, ngid = 0, nlid = 0, nimp = 0, nexp = 0;
  ZOLTAN_ID_PTR ig = nullptr, il = nullptr, eg = nullptr, el = nullptr;
  int *ip = nullptr, *ipart = nullptr, *ep = nullptr, *epart = nullptr;
  const int rc = Zoltan_LB_Partition(impl_->zz, &changes, &ngid, &nlid, &nimp, &ig, &il, &ip, &ipart, &nexp, &eg, &el, &ep, &epart);
  Zoltan_LB_Free_Part(&ig, &il, &ip, &ipart);
  Zoltan_LB_Free_Part(&eg, &el, &ep, &epart);
  impl_->xyz = nullptr;
  impl_->ids = nullptr;
  impl_->weight = nullptr;
  if (rc != ZOLTAN_OK) throw std::runtime_error("Zoltan's RCB partition failed (code " + std::to_string(rc) + ")");
}

int Partition::owner(const double* x) const {
  if (!impl_->zz) return 0;
  double p[3] = {x[0], x[1], dim_ == 3 ? x[2] : 0.0};
  int proc = 0;
  Zoltan_LB_Point_Assign(impl_->zz, p, &proc);
  return proc;
}

void Partition::ranks_in_box(const double* lo, const double* hi, std::vector<int>& out) const {
  out.clear();
  if (!impl_->zz) {
    out.push_back(0);
    return;
  }
  out.resize(static_cast<std::size_t>(comm_.size()));
  int n = 0;
  Zoltan_LB_Box_Assign(impl_->zz, lo[0], lo[1], dim_ == 3 ? lo[2] : 0.0, hi[0], hi[1], dim_ == 3 ? hi[2] : 0.0, out.data(), &n);
  out.resize(static_cast<std::size_t>(n));
}

void Partition::part_box(int r, double* lo, double* hi) const {
  for (int d = 0; d < dim_; ++d) {
    lo[d] = -1e300;
    hi[d] = 1e300;
  }
  if (!impl_->zz) return;
  int nd = 0;
  double b[6] = {0, 0, 0, 0, 0, 0};
  Zoltan_RCB_Box(impl_->zz, r, &nd, &b[0], &b[1], &b[2], &b[3], &b[4], &b[5]);
  for (int d = 0; d < dim_; ++d) {
    lo[d] = b[d];
    hi[d] = b[3 + d];
  }
}

#else

struct Partition::Impl {};
Partition::Partition(const Comm& comm, int dim) : impl_(std::make_unique<Impl>()), comm_(comm), dim_(dim) {}
Partition::~Partition() = default;
void Partition::balance(const std::vector<double>&, const std::vector<unsigned>&, const std::vector<float>&) { ++balances_; }
int Partition::owner(const double*) const { return 0; }
void Partition::ranks_in_box(const double*, const double*, std::vector<int>& out) const { out.assign(1, 0); }
void Partition::part_box(int, double* lo, double* hi) const {
  for (int d = 0; d < dim_; ++d) {
    lo[d] = -1e300;
    hi[d] = 1e300;
  }
}

#endif

}  // namespace seiche::parallel

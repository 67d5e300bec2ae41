add_library(seiche_core
  seiche/core/error.cpp
  seiche/core/isa.cpp
  seiche/particles/particle_set.cpp
  seiche/neighbors/cell_list.cpp
  seiche/neighbors/wall_distance.cpp
  seiche/schemes/wcsph.cpp
  seiche/schemes/riemann_rates.cpp
  seiche/schemes/isph.cpp
  seiche/schemes/isph_pressure.cpp
  seiche/schemes/shifting.cpp
  seiche/schemes/turbulence.cpp
  seiche/schemes/surface_tension.cpp
  seiche/boundaries/free_surface.cpp
  seiche/boundaries/open_boundary.cpp
  seiche/boundaries/floating_body.cpp
  seiche/boundaries/body_contact.cpp
  seiche/integrators/integrator.cpp
  seiche/device/device_wcsph.cpp
  seiche/geometry/shapes.cpp
  seiche/geometry/mesh.cpp
  seiche/geometry/heightmap.cpp
  seiche/geometry/lattice_fill.cpp
  seiche/geometry/surface_probe.cpp
  seiche/geometry/build_particles.cpp
  seiche/geometry/particle_estimate.cpp
  seiche/io/atomic_file.cpp
  seiche/io/case_schema.cpp
  seiche/io/case_reader.cpp
  seiche/io/expression.cpp
  seiche/io/csv_series.cpp
  seiche/io/csv_table.cpp
  seiche/io/checkpoint.cpp
  seiche/io/vtu_writer.cpp
  seiche/run/progress.cpp
  seiche/run/simulation.cpp
  seiche/run/threads.cpp
  seiche/run/run_lock.cpp
  seiche/parallel/comm.cpp
  seiche/parallel/partition.cpp
  seiche/parallel/domain.cpp
  seiche/parallel/distributed_step.cpp
  seiche/parallel/isph_ranks.cpp
)
target_include_directories(seiche_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The instruction-set check runs before any other code and must not itself use what it checks:
# it is compiled for baseline x86-64, and told the build's own level by the macros.
set_source_files_properties(seiche/core/isa.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<BOOL:${SEICHE_X86}>:-march=x86-64>"
  COMPILE_DEFINITIONS "SEICHE_BUILD_MARCH=\"${SEICHE_ARCH}\";SEICHE_BUILD_AVX512=${SEICHE_HAS_AVX512};SEICHE_BUILD_AVX2=${SEICHE_HAS_AVX2};SEICHE_BUILD_AVX=${SEICHE_HAS_AVX};SEICHE_BUILD_SSE42=${SEICHE_HAS_SSE42}")
target_link_libraries(seiche_core
  PUBLIC seiche_options OpenMP::OpenMP_CXX fmt::fmt PkgConfig::XXHASH
  PRIVATE Eigen3::Eigen CGAL::CGAL nanoflann::nanoflann
  PRIVATE seiche_warnings tomlplusplus::tomlplusplus muparser::muparser ${CSV_LIBRARY})
target_include_directories(seiche_core SYSTEM PRIVATE ${CSV_INCLUDE_DIR} ${BULLET_INCLUDE_DIR})
target_link_libraries(seiche_core PRIVATE ${BULLET_COLLISION_LIBRARY} ${BULLET_MATH_LIBRARY})
# The double-precision Bullet: its headers must see the same setting as its libraries.
set_source_files_properties(seiche/boundaries/body_contact.cpp PROPERTIES COMPILE_DEFINITIONS BT_USE_DOUBLE_PRECISION)
if(SEICHE_WITH_CUDA)
  # The device engine's CUDA space, an object library of its own: it sees the project's headers
  # and CUDA's, none of the system include folders the host sources name (an -isystem
  # /usr/include breaks the standard library's include_next under nvcc).
  add_library(seiche_cuda OBJECT seiche/device/device_wcsph_cuda.cu)
  target_include_directories(seiche_cuda PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(seiche_cuda PRIVATE seiche_options seiche_warnings CUDA::cudart_static)
  target_compile_options(seiche_cuda PRIVATE --expt-relaxed-constexpr)
  target_sources(seiche_core PRIVATE $<TARGET_OBJECTS:seiche_cuda>)
  target_compile_definitions(seiche_core PUBLIC SEICHE_HAVE_CUDA=1)
  target_link_libraries(seiche_core PRIVATE CUDA::cudart_static)
  # Where the CUDA runtime libraries that CMake adds to every link of a CUDA-holding library are.
  target_link_directories(seiche_core PUBLIC ${CUDAToolkit_LIBRARY_DIR})
endif()
if(SEICHE_WITH_MPI)
  target_compile_definitions(seiche_core PUBLIC SEICHE_WITH_MPI=1)
  target_link_libraries(seiche_core PRIVATE MPI::MPI_CXX ${ZOLTAN_LIBRARY} ${HYPRE_LIBRARY})
  target_include_directories(seiche_core SYSTEM PRIVATE ${ZOLTAN_INCLUDE_DIR} ${HYPRE_INCLUDE_DIR})
endif()

# Validation (`seiche validate`): error norms, observed order and GCI, analytical solutions, kernel
# moments, reference data, the report. The comparison modules, one file per case in
# seiche/validation/cases/, register themselves by name: they are an object library, so that
# every module is linked, and a new file there is a new case.
add_library(seiche_validation
  seiche/validation/norms.cpp
  seiche/validation/analytical.cpp
  seiche/validation/reference_data.cpp
  seiche/validation/report.cpp
  seiche/validation/case_registry.cpp
  seiche/validation/case_setup.cpp
)
target_link_libraries(seiche_validation
  PUBLIC seiche_core
  PRIVATE seiche_warnings tomlplusplus::tomlplusplus)
file(GLOB SEICHE_VALIDATION_CASES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seiche/validation/cases/*.cpp)
add_library(seiche_validation_cases OBJECT ${SEICHE_VALIDATION_CASES})
target_link_libraries(seiche_validation_cases PUBLIC seiche_validation PRIVATE seiche_warnings)

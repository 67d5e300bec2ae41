// libFuzzer target: the checkpoint reader, seiche::read_checkpoint_data<D> (io/checkpoint.hpp), on
// a checkpoint's bytes in memory.
//
// A checkpoint ends with the XXH3-64 checksum of everything before it, and a file whose checksum
// does not match is refused before anything else is read: random bytes never get further. So the
// fuzz input is taken as the body of a checkpoint, without its 8-byte trailer, and the target
// appends the body's own XXH3-64 before calling the reader: every input then reaches the parser
// behind the checksum. The corpus (fuzz/corpus/checkpoint/, and the seeds that checkpoint_seeds
// writes) holds real checkpoint bodies. Each input is also given to the reader once as it is, so
// that the checks before and of the checksum are explored too. Both dimensions read each input.
//
// The expected outcome for a damaged checkpoint is a std::runtime_error. A finding is anything
// else: another exception type (std::length_error, std::bad_alloc, ...), a crash, a sanitizer
// report, a hang or a huge allocation. docs/fuzzing.md says how to build, run and extend this.

#include <xxhash.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <typeinfo>

#include "seiche/io/checkpoint.hpp"

namespace {

template <int D>
void read_one(const std::string& bytes) {
  seiche::RunState rs;
  seiche::ParticleSet<D> ps;
  try {
    seiche::read_checkpoint_data<D>(bytes, "fuzz/checkpoint.bin", rs, ps);
  } catch (const std::runtime_error&) {
    // refused as damaged or from another build, as the reader promises
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\ncheckpoint_fuzzer: FINDING: exception other than std::runtime_error escaped "
                         "read_checkpoint_data<%d>: %s: %s\n", D, typeid(e).name(), e.what());
    std::fflush(stderr);
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string raw(reinterpret_cast<const char*>(data), size);
  // The input as a body, with its own valid checksum appended.
  std::string sealed = raw;
  const std::uint64_t sum = XXH3_64bits(raw.data(), raw.size());
  sealed.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  read_one<2>(sealed);
  read_one<3>(sealed);
  // The input as a whole file (its last 8 bytes taken as the checksum).
  read_one<2>(raw);
  return 0;
}

#pragma once
// Errors. InputError is a user's mistake in a case file or on the command line: it names the
// file, the key and the line so that the message alone says what to fix. RunError is a run
// that cannot go on (a NaN, a collapsed time step); it names the step, time and particle.

#include <stdexcept>
#include <string>

namespace seiche {

struct SourcePlace {
  std::string file;  // empty when the value did not come from a file
  std::string key;   // dotted path, e.g. "sph.dp" or "geometry[2].min"
  int line = 0;      // 1-based; 0 when unknown
  int column = 0;
};

class InputError : public std::runtime_error {
 public:
  InputError(SourcePlace place, const std::string& message);
  const SourcePlace& place() const { return place_; }
  const std::string& message() const { return message_; }

 private:
  SourcePlace place_;
  std::string message_;
};

class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A RunError that every rank of a distributed run raises together, at the same step (a stop on
// request, an unstable state the ranks found together): the ranks end in order, not by MPI_Abort.
class AgreedRunError : public RunError {
 public:
  using RunError::RunError;
};

}  // namespace seiche

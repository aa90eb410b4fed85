#pragma once
// The three ways a run can end early. The command-line tool maps them to exit
// codes (InputError 2, ComputeError 3, Cancelled 4); the GUI shows what() as is.
#include <stdexcept>
#include <string>

namespace fc {

// The user's input is unusable: a file that cannot be read, a surface with a
// hole, an endpoint nowhere near the vessel. what() names the file or the
// parameter and says what to change.
class InputError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// The input was accepted but a stage could not finish: the solver diverged,
// TetGen failed, no isobar reached an outlet.
class ComputeError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// Progress::Check() throws this once cancellation was requested.
class Cancelled : public std::runtime_error {
public:
  Cancelled() : std::runtime_error("cancelled") {}
};

// "(x, y, z)" with two decimals, for messages that point at a place.
std::string FormatPoint(const double p[3]);

} // namespace fc

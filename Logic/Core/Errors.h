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

// How FormatPoint writes a point. Geometry is in the file's coordinates
// (LPS for everything Slicer reads); inside Slicer, whose views show world
// RAS, messages name points in RAS and say so.
enum class MessagePointFrame { File, SlicerRas };

// For the current thread, until destroyed (the thread that runs a pipeline
// sets it; the frame of the thread that made the scope is restored).
class ScopedMessagePointFrame {
public:
  explicit ScopedMessagePointFrame(MessagePointFrame frame);
  ~ScopedMessagePointFrame();
  ScopedMessagePointFrame(const ScopedMessagePointFrame&) = delete;
  ScopedMessagePointFrame& operator=(const ScopedMessagePointFrame&) = delete;

private:
  MessagePointFrame Previous;
};

// "(x, y, z)" with two decimals, for messages that point at a place; p in
// LPS file coordinates. In the SlicerRas frame: "RAS (-x, -y, z)".
std::string FormatPoint(const double p[3]);

} // namespace fc

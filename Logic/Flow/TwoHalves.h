#pragma once
// Work split in two fixed halves, the second on another thread. The split
// depends only on the size, never on the machine or VTK_SMP_MAX_THREADS, so
// every result is bit-identical run to run.
#include <future>

namespace fc {

// body(begin, end) over [0, count): [0, count/2) here, the rest on a second thread.
template <class Body>
void ForTwoHalves(int count, const Body& body)
{
  const int middle = count / 2;
  auto second = std::async(std::launch::async, [&] { body(middle, count); });
  body(0, middle);
  second.get();
}

} // namespace fc

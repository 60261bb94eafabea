// Box2D 2.4's profiling clock, switched off.
//
// b2World::Step times itself and every island with b2Timer (gettimeofday), only to fill
// b2World::GetProfile(), which swarmbt never reads. Each robot is an island, so a step reads the
// clock about six times per robot: measured on the 2-core development machine, 1,024 free
// robots take 0.58 µs per robot and Box2D step with the clock and 0.24 µs without it (bench/
// simulation.cpp). Debian's libbox2d 2.4.1 has no switch for it, but it calls b2Timer through
// its PLT, so these definitions, linked into the program, take the place of the library's:
// the clock always reads 0 ms. Nothing Box2D computes depends on the clock (it is profiling
// only), so every result stays the same to the last bit; b2World::GetProfile() reads 0.
//
// With a static libbox2d these definitions would clash with the library's at link time: then
// drop this file from sim/CMakeLists.txt (the simulation is the same, only slower).
#include <box2d/b2_timer.h>

#include "sim/box2d_timer.h"

b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}

void b2Timer::Reset() {}

float b2Timer::GetMilliseconds() const { return 0.0f; }

namespace swarmbt::sim {

bool box2dClockOff() {
  const b2Timer timer;
  return timer.GetMilliseconds() == 0.0f;
}

}  // namespace swarmbt::sim

#pragma once

namespace swarmbt::sim {

/// Whether Box2D's profiling clock is switched off (sim/box2d_timer.cpp): true when the
/// program's b2Timer, which always reads 0 ms, took the place of the library's. World's
/// constructor calls it, which also links that file into every program that uses World.
bool box2dClockOff();

}  // namespace swarmbt::sim

#pragma once
// The exit codes every program of the project returns (README "Exit codes"): a script that
// runs heli-sim, heli-launch or one service reads the same number the same way.

namespace heli {

constexpr int kExitOk = 0;        ///< done (a service: clean stop on mode=stop or SIGTERM)
constexpr int kExitConfig = 1;    ///< bad command line or input file (the message names the field)
constexpr int kExitRuntime = 2;   ///< DDS or another run-time failure; a run could not be set up
constexpr int kExitFailsafe = 3;  ///< the run failed safe, diverged or missed its criteria
constexpr int kExitOutput = 4;    ///< results could not be written
/// A loop service stopped on its own because its supervisor was lost.
constexpr int kExitSupervisorLost = 5;

}  // namespace heli

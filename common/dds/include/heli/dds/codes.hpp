#pragma once
// The numeric codes the IDL carries in octets (idl/*.idl), as C++ enums. The IDL stays plain
// numbers (bounded, plain types for data-sharing); these enums give them names in code.
#include <cstdint>

namespace heli::dds {

/// Heartbeat.service.
enum class ServiceId : std::uint8_t { kPlant = 0, kSensors = 1, kController = 2, kSupervisor = 3 };
constexpr std::uint8_t kServiceIdMax = 3;

/// Heartbeat.state. kArmed came last and took the next free code, so the older codes keep
/// their values on the wire.
enum class ServiceState : std::uint8_t {
  kStarting = 0,
  kReady = 1,  ///< up, waiting for mode=arm
  kRunning = 2,
  kHolding = 3,
  kStopping = 4,
  kArmed = 5  ///< mode=arm of its run received, waiting for mode=run
};
constexpr std::uint8_t kServiceStateMax = 5;

/// ModeCommand.mode.
enum class Mode : std::uint8_t { kIdle = 0, kArm = 1, kRun = 2, kHold = 3, kStop = 4 };
constexpr std::uint8_t kModeMax = 4;

/// ModeCommand.clock: realtime (each service on its own steady_clock) or lockstep (the plant
/// steps only when the command for its step has arrived).
enum class ClockMode : std::uint8_t { kRealtime = 0, kLockstep = 1 };
constexpr std::uint8_t kClockModeMax = 1;

/// RunStatus.state (mirrors heli::sim::RunStatus, plus aborted by the supervisor).
enum class RunState : std::uint8_t {
  kNotStarted = 0,
  kRunning = 1,
  kCompleted = 2,
  kDiverged = 3,
  kAborted = 4
};
constexpr std::uint8_t kRunStateMax = 4;

/// RunStatus.failsafe, ordered by severity (PX4's rule: the most severe triggered wins).
enum class Failsafe : std::uint8_t { kNone = 0, kWarning = 1, kHold = 2, kStop = 3 };
constexpr std::uint8_t kFailsafeMax = 3;

/// SensorSample.fresh_mask / dropped_mask bits.
constexpr std::uint8_t kSensorBitGyro = 1U << 0U;
constexpr std::uint8_t kSensorBitAccel = 1U << 1U;
constexpr std::uint8_t kSensorBitAttitude = 1U << 2U;
constexpr std::uint8_t kSensorMaskAll = kSensorBitGyro | kSensorBitAccel | kSensorBitAttitude;

/// ActuatorCommand.flags bits.
constexpr std::uint8_t kCommandFlagInputRejected = 1U << 0U;  ///< ADRC held its last valid output
constexpr std::uint8_t kCommandFlagSaturated = 1U << 1U;      ///< an actuator limit clamped
constexpr std::uint8_t kCommandFlagFailsafeHold = 1U << 2U;   ///< the controller holds trim
/// AttitudeReference.flags: next_euler_rad holds the reference of step + 1.
constexpr std::uint8_t kReferenceFlagNext = 1U << 0U;
constexpr std::uint8_t kReferenceFlagsAll = kReferenceFlagNext;
constexpr std::uint8_t kCommandFlagsAll =
    kCommandFlagInputRejected | kCommandFlagSaturated | kCommandFlagFailsafeHold;

}  // namespace heli::dds

#pragma once
// Topic names of the distributed services, the rate each loop topic runs at, and the deadline
// that goes with a rate. One place, so that every service and test agrees on them.
#include <algorithm>

namespace heli::dds {

// --- Loop topics (QoS profile "loop_stream") ---------------------------------------------------
constexpr const char* kTopicPlantState = "heli/plant_state";      ///< plant -> sensors, supervisor
constexpr const char* kTopicSensorSample = "heli/sensor_sample";  ///< sensors -> controller
constexpr const char* kTopicActuatorCommand = "heli/actuator_command";  ///< controller -> plant
constexpr const char* kTopicAttitudeReference =
    "heli/attitude_reference";  ///< supervisor -> controller
constexpr const char* kTopicControllerTelemetry =
    "heli/controller_telemetry";  ///< controller -> supervisor

// --- Heartbeats (QoS profile "heartbeat"), one topic per service (one reader each in the
// supervisor: 2.9 can miss a liveliness callback when one writer has several readers) -----------
constexpr const char* kTopicHeartbeatPlant = "heli/heartbeat/plant";
constexpr const char* kTopicHeartbeatSensors = "heli/heartbeat/sensors";
constexpr const char* kTopicHeartbeatController = "heli/heartbeat/controller";
constexpr const char* kTopicHeartbeatSupervisor = "heli/heartbeat/supervisor";

// --- Latched topics (QoS profile "latched") ----------------------------------------------------
constexpr const char* kTopicModeCommand = "heli/mode_command";  ///< supervisor -> all
constexpr const char* kTopicRunStatus = "heli/run_status";      ///< supervisor -> operators

// --- QoS profile names in deploy/dds/profiles.xml ----------------------------------------------
constexpr const char* kProfileShm = "shm";                   ///< participant: SHM transport only
constexpr const char* kProfileUdpLoopback = "udp_loopback";  ///< participant: UDPv4 on 127.0.0.1
/// participant: UDPv4 on one interface address, unicast discovery of named peer hosts, no
/// multicast. Per host, so not in deploy/dds/profiles.xml: deploy/dds/make_lan_profiles.sh
/// writes a profiles file holding it (multi-host runs, README "Across hosts").
constexpr const char* kProfileLan = "lan";
constexpr const char* kQosLoopStream = "loop_stream";           ///< best effort, keep last 1
constexpr const char* kQosLoopStreamCopy = "loop_stream_copy";  ///< loop_stream, data-sharing off
constexpr const char* kQosLatched = "latched";                  ///< reliable, transient local
constexpr const char* kQosHeartbeat = "heartbeat";              ///< manual-by-topic liveliness

// --- Rates [Hz]
// -----------------------------------------------------------------------------------
/// Plant RK4 step rate: the scenario default plant_rate_hz (heli::scenario::Scenario).
constexpr double kPlantStateRateHz = 1000.0;
/// The sensor suite runs at the plant's base rate (its decimations are per base step).
constexpr double kSensorSampleRateHz = 1000.0;
/// The ADRC rate: the scenario default controller_rate_hz (h = 1 ms in the paper's gains).
constexpr double kActuatorCommandRateHz = 1000.0;
/// One reference per controller step, as heli-sim samples the scenario's reference.
constexpr double kAttitudeReferenceRateHz = 1000.0;
/// Telemetry of every controller step.
constexpr double kControllerTelemetryRateHz = 1000.0;
/// Heartbeat rate; the heartbeat lease (0.5 s in profiles.xml) is 5 of its periods.
constexpr double kHeartbeatRateHz = 10.0;

/// The floor of every deadline [s]: Fast DDS 2.9 truncates deadline timers to whole
/// milliseconds, so shorter deadlines raise false alarms (docs/fastdds-notes.md §2).
constexpr double kMinDeadlineS = 0.005;
/// Periods a loop topic may miss before its deadline fires: one late sample is jitter, two are
/// a stall (docs/fastdds-notes.md §2: keep deadlines >= 2 periods).
constexpr double kDeadlinePeriods = 2.0;

/// Lockstep: a plant sends PlantState(k) again when no command for step k came within this [s]
/// (the loop topics are best effort: a lost sample must not stall the run; docs/hil-contract.md).
constexpr double kLockstepRetransmitS = 0.050;

/// Deadline [s] for a topic published at rate_hz [Hz] (> 0): max(2 periods, 5 ms).
constexpr double deadline_for_rate(double rate_hz) {
  return std::max(kDeadlinePeriods / rate_hz, kMinDeadlineS);
}

}  // namespace heli::dds

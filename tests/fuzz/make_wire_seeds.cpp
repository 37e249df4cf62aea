// make_wire_seeds OUT_DIR: writes the wire targets' seed corpus, OUT_DIR/<target>/{le,be}.bin:
// each message's valid sample (wire_samples.hpp) as a SerializedPayload_t in little-endian CDR,
// as our writers send it, and in big-endian CDR, which a reader must accept too. Run at build
// time, so no binary seed is committed.
#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "actuator_command.h"
#include "attitude_reference.h"
#include "controller_telemetry.h"
#include "heartbeat.h"
#include "mode_command.h"
#include "plant_state.h"
#include "run_status.h"
#include "sensor_sample.h"
#include "wire_samples.hpp"

namespace {

namespace fs = std::filesystem;
namespace cdr = eprosima::fastcdr;

template <typename Msg>
void write_seeds(const fs::path& out, const char* target) {
  const Msg m = heli::fuzz::valid_sample<Msg>();
  fs::create_directories(out / target);
  for (const auto& [name, endian] : {std::pair{"le.bin", cdr::Cdr::LITTLE_ENDIANNESS},
                                     std::pair{"be.bin", cdr::Cdr::BIG_ENDIANNESS}}) {
    // The encapsulation header takes 4 octets; the body is at most the type's bound.
    std::vector<char> buf(4 + Msg::getMaxCdrSerializedSize());
    cdr::FastBuffer fb(buf.data(), buf.size());
    cdr::Cdr ser(fb, endian, cdr::Cdr::DDS_CDR);
    ser.serialize_encapsulation();
    m.serialize(ser);
    std::ofstream f(out / target / name, std::ios::binary | std::ios::trunc);
    f.write(buf.data(), static_cast<std::streamsize>(ser.getSerializedDataLength()));
    if (!f) throw std::runtime_error("cannot write " + (out / target / name).string());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: make_wire_seeds OUT_DIR\n";
    return 1;
  }
  try {
    const fs::path out = argv[1];
    write_seeds<heli::msg::PlantState>(out, "fuzz_wire_plant_state");
    write_seeds<heli::msg::SensorSample>(out, "fuzz_wire_sensor_sample");
    write_seeds<heli::msg::ActuatorCommand>(out, "fuzz_wire_actuator_command");
    write_seeds<heli::msg::AttitudeReference>(out, "fuzz_wire_attitude_reference");
    write_seeds<heli::msg::ControllerTelemetry>(out, "fuzz_wire_controller_telemetry");
    write_seeds<heli::msg::Heartbeat>(out, "fuzz_wire_heartbeat");
    write_seeds<heli::msg::ModeCommand>(out, "fuzz_wire_mode_command");
    write_seeds<heli::msg::RunStatus>(out, "fuzz_wire_run_status");
  } catch (const std::exception& e) {
    std::cerr << "make_wire_seeds: " << e.what() << "\n";
    return 4;
  }
  return 0;
}

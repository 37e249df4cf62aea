// heli-controller: the three-channel ADRC as a DDS service (see controller_app.hpp).
#include "controller_app.hpp"
#include "heli/runtime/service_main.hpp"

int main(int argc, char** argv) {
  return heli::runtime::service_main_of<heli::services::ControllerApp>(argc, argv);
}

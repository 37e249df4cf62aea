# Hardware in the loop with compose: an override that puts a bridge program in the plant
# container instead of heli-plant (the contract: docs/hil-contract.md). heli-plant-linear
# stands in for the hardware here: an independent linear hover model serving the same topics in
# realtime. For real hardware, build an image FROM localhost/heli that adds the bridge program
# (and the devices it needs: `devices:` below), then name that image and program here.
#
#   HELI_MODE=realtime HELI_SCENARIO=hil_linear.yaml docker-compose \
#     -f deploy/compose/docker-compose.yml -f deploy/compose/docker-compose.hil.yml up -d
version: "3.9"

services:
  plant:
    command: ["sh", "-c", "exec heli-plant-linear $$HELI_ARGS"]
    # The bridge's own identity (the plant's rights): make_pki.sh issue DIR NAME plant for a
    # real one, and mount its hosts/NAME/ here.
    volumes:
      - ${HELI_PKI_DIR:-../../build/security}/hosts/bridge:/security:ro
    # image: localhost/heli-bridge:latest
    # devices: ["/dev/ttyUSB0:/dev/ttyUSB0"]

# The heli services as one image, built from Debian 12 packages only (nothing downloaded but
# Debian's own packages). Stages:
#   runtime-base  the runtime libraries, python3-matplotlib for the plots, fastdds-tools
#   build         compiles the four services and heli-launch with the host's CMake project
#   prebuilt      runtime-base + the binaries of a host build in build/bin (a Debian 12 host
#                 only: same libraries); the container test (deploy.compose_run) uses it so
#                 that it tests the deployment, not a second 8-minute compile on 2 cores
#   runtime       (default) runtime-base + the build stage's binaries
#
#   podman build -f deploy/Dockerfile -t heli .          (or docker build; context = repo root)
#   podman build --build-arg BASE_IMAGE=localhost/localbase ...   (a locally made bookworm base)
#   podman build --target prebuilt -t localhost/heli .   (after ./tests/run.sh or deploy/run.sh)
#
# Paths are the same in every stage (/opt/heli): the services find deploy/ and the plot script
# through HELI_DEPLOY_DIR and HELI_PLOT_SCRIPT.
ARG BASE_IMAGE=debian:bookworm

FROM ${BASE_IMAGE} AS runtime-base
ENV DEBIAN_FRONTEND=noninteractive
# Runtime libraries of the binaries (ldd), python3-matplotlib for the supervisor's plots, and
# fastdds-tools for a Discovery Server container (`fastdds discovery`).
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends \
      libfastrtps2.9 libfastcdr1 libyaml-cpp0.7 libspdlog1.10 libfmt9 libzstd1 \
      python3 python3-matplotlib python3-numpy fastdds-tools \
 && rm -rf /var/lib/apt/lists/*
# HELI_IN_CONTAINER=1: the compose_ DDS profiles are accepted only in this image.
ENV PATH=/opt/heli/build/bin:$PATH \
    HELI_IN_CONTAINER=1 \
    HELI_DEPLOY_DIR=/opt/heli/deploy \
    HELI_PLOT_SCRIPT=/opt/heli/common/report/plot_run.py
WORKDIR /opt/heli
# Each compose service names its program; alone, the image prints the launcher's help.
CMD ["heli-launch", "--help"]

FROM ${BASE_IMAGE} AS build
ENV DEBIAN_FRONTEND=noninteractive
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends \
      cmake ninja-build g++ pkg-config \
      libeigen3-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libspdlog-dev libfmt-dev \
      libzstd-dev libfastrtps-dev libfastcdr-dev fastddsgen default-jre-headless \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /opt/heli
COPY CMakeLists.txt ./
COPY cmake cmake
COPY idl idl
COPY common common
COPY services services
COPY deploy deploy
RUN cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DHELI_BUILD_TESTS=OFF -DHELI_BUILD_BENCHMARKS=OFF -DHELI_WARNINGS_AS_ERRORS=OFF \
 && cmake --build build --target heli-plant heli-sensors heli-controller heli-supervisor \
      heli-launch heli-plant-linear

FROM runtime-base AS prebuilt
COPY build/bin/ /opt/heli/build/bin/
COPY deploy/ /opt/heli/deploy/
COPY common/report/plot_run.py /opt/heli/common/report/plot_run.py

FROM runtime-base AS runtime
COPY --from=build /opt/heli/build/bin/ /opt/heli/build/bin/
COPY --from=build /opt/heli/deploy/ /opt/heli/deploy/
COPY --from=build /opt/heli/common/report/plot_run.py /opt/heli/common/report/plot_run.py

# Umbra in containers: a build stage that compiles the project with the same
# installer as the README (scripts/install-deps.sh), and a slim runtime stage
# with the three programs, their runtime libraries (no -dev packages), the
# Fast DDS profiles and the scenarios. Build from the repository root:
#   docker build -f docker/Dockerfile -t localhost/umbra:latest .
# BASE lets machines without a registry use a local image, e.g.
#   podman build --network host --build-arg BASE=localhost/debian-base:bookworm ...
# (docs/containers.md).
ARG BASE=debian:bookworm-slim

# ------------------------------------------------------------------- deps
# The build dependencies alone, so that this layer stays cached (and can be
# tagged) while the sources change.
FROM ${BASE} AS deps
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /src
COPY scripts/install-deps.sh scripts/install-deps.sh
RUN scripts/install-deps.sh && rm -rf /var/lib/apt/lists/*

# ------------------------------------------------------------------ build
FROM deps AS build
COPY . .
# Empty: one compile job per core.
ARG UMBRA_JOBS=
RUN cmake -S . -B /build -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DUMBRA_BUILD_TESTS=OFF -DUMBRA_BUILD_BENCH=OFF -DUMBRA_WERROR=OFF \
 && cmake --build /build --target umbra umbra-agent umbra-sim -j "${UMBRA_JOBS:-$(nproc)}" \
 && strip /build/bin/umbra /build/bin/umbra-agent /build/bin/umbra-sim

# ---------------------------------------------------------------- runtime
FROM ${BASE} AS runtime
ENV DEBIAN_FRONTEND=noninteractive
# The shared libraries of the three programs (ldd of a build), no -dev packages.
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends \
      libfastrtps2.9 libfastcdr1 libyaml-cpp0.7 libspdlog1.10 libfmt9 libgmp10 libmpfr6 libssl3 \
 && rm -rf /var/lib/apt/lists/*
COPY --from=build /build/bin/umbra /build/bin/umbra-agent /build/bin/umbra-sim /usr/local/bin/
COPY transport/profiles/umbra_profiles.xml /usr/local/share/umbra/umbra_profiles.xml
# The optional Discovery Server is an Umbra process too (see the file).
COPY docker/discovery_server.xml /usr/local/share/umbra/discovery_server.xml
COPY scenarios /usr/local/share/umbra/scenarios
# Fail the build if a library is missing.
RUN ! ldd /usr/local/bin/umbra /usr/local/bin/umbra-agent /usr/local/bin/umbra-sim | grep "not found"
# DDS over UDPv4 on the container network (umbra_network): shared memory does
# not cross containers. No DEFAULT_FASTRTPS_PROFILES.xml from the working dir.
ENV UMBRA_TRANSPORT=network \
    UMBRA_PROFILES=/usr/local/share/umbra/umbra_profiles.xml \
    SKIP_DEFAULT_XML_FILE=1
WORKDIR /runs
CMD ["umbra", "--help"]

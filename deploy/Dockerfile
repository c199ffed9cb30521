# dcquad-server image: multi-stage on Debian 12.
#   docker build -f deploy/Dockerfile -t dcquad-server:dev .      (from the repository root)
# Build stage: exactly the README's commands (scripts/setup.sh installs the Debian packages,
# scripts/build.sh configures and builds Release with Ninja; extra arguments go to cmake).
# Runtime stage: only the shared libraries dcquad-server links, a non-root user, a health check.

FROM debian:12 AS build
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /src
COPY . /src
RUN bash scripts/setup.sh \
 && bash scripts/build.sh -DDCQUAD_BUILD_TESTS=OFF -DDCQUAD_BUILD_BENCH=OFF -DDCQUAD_BUILD_SERVICE=ON \
 && strip build/bin/dcquad-server build/bin/dcquad

FROM debian:12-slim AS runtime
ENV DEBIAN_FRONTEND=noninteractive
# The runtime libraries of build/bin/dcquad-server and build/bin/dcquad (ldd, mapped to Debian 12
# packages with dpkg -S; see deploy/README.md "Runtime libraries").
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends \
      libgrpc++1.51 libgrpc29 libprotobuf32 libabsl20220623 libc-ares2 libre2-9 libssl3 \
      libtbb12 libspdlog1.10 libfmt9 libopenmesh1 libgmp10 \
      coinor-libcbc3 coinor-libcgl1 coinor-libclp1 coinor-libosi1v5 coinor-libcoinutils3v5 \
      coinor-libbonmin4 coinor-libipopt1v5 libmumps-seq-5.5 libscotch-7.0 libblas3 liblapack3 \
      zlib1g libbz2-1.0 liblzma5 ca-certificates \
 && rm -rf /var/lib/apt/lists/*
RUN groupadd --system --gid 10001 dcquad \
 && useradd --system --uid 10001 --gid dcquad --home-dir /var/lib/dcquad --create-home --shell /usr/sbin/nologin dcquad \
 && mkdir -p /var/lib/dcquad/spool && chown -R dcquad:dcquad /var/lib/dcquad
COPY --from=build /src/build/bin/dcquad-server /src/build/bin/dcquad /usr/local/bin/
USER 10001:10001
WORKDIR /var/lib/dcquad
# 50051: gRPC (Remesher on standalone/coordinator, TaskService on workers); 8081: plaintext
# grpc.health.v1 for probes; 9090: Prometheus /metrics.
EXPOSE 50051 8081 9090
HEALTHCHECK --interval=15s --timeout=5s --start-period=10s --retries=3 \
  CMD ["dcquad-server", "--health-check", "127.0.0.1:8081"]
ENTRYPOINT ["dcquad-server", "--listen", "0.0.0.0:50051", "--health-listen", "0.0.0.0:8081", \
            "--metrics-port", "9090", "--metrics-host", "0.0.0.0", "--spool", "/var/lib/dcquad/spool"]
CMD ["--role", "standalone"]

# One coordinator and N workers on one Docker host (deploy/README.md "Docker Compose").
#   docker compose -f deploy/docker-compose.yml up --build --scale worker=3
# Clients talk to the coordinator on localhost:50051 (metrics on localhost:9090/metrics). Docker's
# DNS answers "worker" with every worker container's address; the coordinator balances over them
# with gRPC round_robin and re-resolves when a connection drops.
name: dcquad
services:
  coordinator:
    build:
      context: ..
      dockerfile: deploy/Dockerfile
    image: dcquad-server:dev
    command: ["--role", "coordinator", "--workers", "dns:///worker:50051",
              "--task-deadline-ms", "60000", "--task-attempts", "3", "--tasks-per-job", "8"]
    ports:
      - "127.0.0.1:50051:50051"
      - "127.0.0.1:9090:9090"
    volumes:
      - spool:/var/lib/dcquad/spool
    depends_on:
      - worker
    stop_grace_period: 30s
  worker:
    build:
      context: ..
      dockerfile: deploy/Dockerfile
    image: dcquad-server:dev
    command: ["--role", "worker"]
    deploy:
      replicas: 2
      resources:
        limits:
          cpus: "2"
          memory: 2g
    stop_grace_period: 30s
volumes:
  spool:

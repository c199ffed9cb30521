#!/usr/bin/env bash
# Renders deploy/k8s with kustomize and checks the objects an operator relies on (ctest
# dcquad_deploy_kustomize_test). Exit 77 (skipped) when kubectl is not installed.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
if ! command -v kubectl >/dev/null 2>&1; then
  echo "kubectl not found: skipped"
  exit 77
fi
rendered="$(mktemp)"
trap 'rm -f "$rendered"' EXIT
kubectl kustomize "$here/k8s" >"$rendered"
if ! python3 -c 'import yaml' 2>/dev/null; then  # no PyYAML (python3-yaml): check the kinds only
  for kind in Namespace Deployment Service HorizontalPodAutoscaler PodDisruptionBudget PersistentVolumeClaim; do
    grep -q "^kind: $kind\$" "$rendered" || { echo "missing kind $kind"; exit 1; }
  done
  grep -q "clusterIP: None" "$rendered" || { echo "the worker Service is not headless"; exit 1; }
  echo "deploy/k8s renders (kinds checked; install python3-yaml for the full checks)"
  exit 0
fi
python3 - "$rendered" <<'PY'
import sys
import yaml

docs = [d for d in yaml.safe_load_all(open(sys.argv[1])) if d]
by = {(d["kind"], d["metadata"]["name"]): d for d in docs}
def need(kind, name):
    if (kind, name) not in by:
        sys.exit(f"missing {kind}/{name}; have {sorted(by)}")
    return by[(kind, name)]
for d in docs:
    if d["kind"] != "Namespace" and d["metadata"].get("namespace") != "dcquad":
        sys.exit(f"{d['kind']}/{d['metadata']['name']} is not in namespace dcquad")
coord = need("Deployment", "dcquad-coordinator")
worker = need("Deployment", "dcquad-worker")
need("Service", "dcquad-coordinator")
if need("Service", "dcquad-workers")["spec"].get("clusterIP") != "None":
    sys.exit("the worker Service must be headless (clusterIP: None) for round_robin over DNS")
hpa = need("HorizontalPodAutoscaler", "dcquad-worker")
if hpa["spec"]["scaleTargetRef"]["name"] != "dcquad-worker":
    sys.exit("the HPA does not scale the worker Deployment")
if hpa["spec"]["metrics"][0]["resource"]["name"] != "cpu":
    sys.exit("the HPA does not scale on CPU")
pdb = need("PodDisruptionBudget", "dcquad-worker")
if pdb["spec"]["selector"]["matchLabels"] != worker["spec"]["selector"]["matchLabels"]:
    sys.exit("the PodDisruptionBudget does not select the workers")
for dep in (coord, worker):
    name = dep["metadata"]["name"]
    spec = dep["spec"]["template"]["spec"]
    if not spec.get("securityContext", {}).get("runAsNonRoot"):
        sys.exit(f"{name}: not runAsNonRoot")
    c = spec["containers"][0]
    for probe in ("livenessProbe", "readinessProbe"):
        if "grpc" not in c.get(probe, {}):
            sys.exit(f"{name}: {probe} is not a native gRPC probe")
    for k in ("requests", "limits"):
        if not {"cpu", "memory"} <= set(c.get("resources", {}).get(k, {})):
            sys.exit(f"{name}: resources.{k} needs cpu and memory")
    secrets = {v["secret"]["secretName"] for v in spec["volumes"] if "secret" in v}
    if not {"dcquad-tls", "dcquad-token"} <= secrets:
        sys.exit(f"{name}: TLS and token secrets are not mounted")
    args = " ".join(c["args"])
    for flag in ("--tls-cert=", "--tls-key=", "--token-file="):
        if flag not in args:
            sys.exit(f"{name}: {flag} missing")
if "--role=coordinator" not in coord["spec"]["template"]["spec"]["containers"][0]["args"]:
    sys.exit("coordinator: --role=coordinator missing")
if not any(a.startswith("--workers=dns:///dcquad-workers") for a in coord["spec"]["template"]["spec"]["containers"][0]["args"]):
    sys.exit("coordinator: --workers must name the headless worker Service")
print(f"deploy/k8s renders {len(docs)} objects: " + ", ".join(f"{k}/{n}" for k, n in sorted(by)))
PY

# dcquad on Kubernetes: one coordinator (Deployment + Service) and a pool of workers (Deployment +
# headless Service, HPA on CPU, PodDisruptionBudget). Render: kubectl kustomize deploy/k8s
# Apply:  kubectl apply -k deploy/k8s   (after creating the two secrets, see deploy/README.md)
apiVersion: kustomize.config.k8s.io/v1beta1
kind: Kustomization
namespace: dcquad
labels:
  - pairs:
      app.kubernetes.io/part-of: dcquad
    includeSelectors: false
resources:
  - namespace.yaml
  - coordinator.yaml
  - workers.yaml
# Point this at your registry: kustomize edit set image dcquad-server=registry.example.com/dcquad-server:TAG
images:
  - name: dcquad-server
    newName: dcquad-server
    newTag: dev

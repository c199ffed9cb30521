# The workers: stateless TaskService pods (TLS + the same bearer token), behind a headless
# Service so that DNS returns every ready pod's address and the coordinator's gRPC round_robin
# spreads tasks over them (workers close connections after 5 min, so the coordinator re-resolves
# and picks up pods the HPA added). Scaled on CPU; a disruption budget keeps most of them up.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: dcquad-worker
  labels:
    app.kubernetes.io/name: dcquad-worker
    app.kubernetes.io/component: worker
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: dcquad-worker
  template:
    metadata:
      labels:
        app.kubernetes.io/name: dcquad-worker
        app.kubernetes.io/component: worker
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9090"
        prometheus.io/path: /metrics
    spec:
      terminationGracePeriodSeconds: 30
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001  # the mounted secrets are group-readable
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: worker
          image: dcquad-server
          args:
            - --role=worker
            - --worker-slots=2
            - --tls-cert=/etc/dcquad/tls/tls.crt
            - --tls-key=/etc/dcquad/tls/tls.key
            - --token-file=/etc/dcquad/token/token
          ports:
            - {name: grpc, containerPort: 50051}
            - {name: health, containerPort: 8081}
            - {name: metrics, containerPort: 9090}
          readinessProbe:
            grpc:
              port: 8081
            periodSeconds: 5
            failureThreshold: 2
          livenessProbe:
            grpc:
              port: 8081
            initialDelaySeconds: 5
            periodSeconds: 10
            failureThreshold: 3
          resources:
            requests:
              cpu: "2"
              memory: 1Gi
            limits:
              cpu: "2"
              memory: 2Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - {name: tmp, mountPath: /tmp}
            - {name: tls, mountPath: /etc/dcquad/tls, readOnly: true}
            - {name: token, mountPath: /etc/dcquad/token, readOnly: true}
      volumes:
        - name: tmp
          emptyDir: {}
        - name: tls
          secret:
            secretName: dcquad-tls
            defaultMode: 0440
        - name: token
          secret:
            secretName: dcquad-token
            defaultMode: 0440
---
apiVersion: v1
kind: Service
metadata:
  name: dcquad-workers
  labels:
    app.kubernetes.io/name: dcquad-worker
spec:
  clusterIP: None  # headless: DNS answers with every ready worker pod
  selector:
    app.kubernetes.io/name: dcquad-worker
  ports:
    - {name: grpc, port: 50051, targetPort: grpc, appProtocol: grpc}
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: dcquad-worker
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: dcquad-worker
  minReplicas: 2
  maxReplicas: 16
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
  behavior:
    scaleDown:
      stabilizationWindowSeconds: 300
---
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: dcquad-worker
spec:
  minAvailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: dcquad-worker

# The coordinator: the client-facing Remesher service (TLS + bearer token), a spool on a
# PersistentVolumeClaim (accepted jobs survive a pod restart), submesh tasks fanned out to the
# workers through the headless Service with gRPC round_robin. One replica: jobs live in its spool.
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: dcquad-spool
spec:
  accessModes: ["ReadWriteOnce"]
  resources:
    requests:
      storage: 10Gi
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: dcquad-coordinator
  labels:
    app.kubernetes.io/name: dcquad-coordinator
    app.kubernetes.io/component: coordinator
spec:
  replicas: 1
  strategy:
    type: Recreate  # the spool volume is ReadWriteOnce
  selector:
    matchLabels:
      app.kubernetes.io/name: dcquad-coordinator
  template:
    metadata:
      labels:
        app.kubernetes.io/name: dcquad-coordinator
        app.kubernetes.io/component: coordinator
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9090"
        prometheus.io/path: /metrics
    spec:
      terminationGracePeriodSeconds: 60
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        runAsGroup: 10001
        fsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      containers:
        - name: coordinator
          image: dcquad-server
          args:
            - --role=coordinator
            - --workers=dns:///dcquad-workers.dcquad.svc.cluster.local:50051
            - --task-deadline-ms=60000
            - --task-attempts=3
            - --tasks-per-job=16
            - --max-concurrent=2
            - --threads-per-job=1
            - --shutdown-grace=45
            - --tls-cert=/etc/dcquad/tls/tls.crt
            - --tls-key=/etc/dcquad/tls/tls.key
            - --token-file=/etc/dcquad/token/token
            - --worker-tls-ca=/etc/dcquad/tls/ca.crt
            - --worker-tls-name=dcquad-workers.dcquad.svc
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
            initialDelaySeconds: 10
            periodSeconds: 10
            failureThreshold: 3
          resources:
            requests:
              cpu: "1"
              memory: 1Gi
            limits:
              cpu: "2"
              memory: 4Gi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          volumeMounts:
            - {name: spool, mountPath: /var/lib/dcquad/spool}
            - {name: tmp, mountPath: /tmp}
            - {name: tls, mountPath: /etc/dcquad/tls, readOnly: true}
            - {name: token, mountPath: /etc/dcquad/token, readOnly: true}
      volumes:
        - name: spool
          persistentVolumeClaim:
            claimName: dcquad-spool
        - name: tmp
          emptyDir: {}
        - name: tls  # kubectl -n dcquad create secret generic dcquad-tls --from-file=tls.crt --from-file=tls.key --from-file=ca.crt
          secret:
            secretName: dcquad-tls
            defaultMode: 0440
        - name: token  # kubectl -n dcquad create secret generic dcquad-token --from-file=token
          secret:
            secretName: dcquad-token
            defaultMode: 0440
---
apiVersion: v1
kind: Service
metadata:
  name: dcquad-coordinator
  labels:
    app.kubernetes.io/name: dcquad-coordinator
spec:
  type: ClusterIP
  selector:
    app.kubernetes.io/name: dcquad-coordinator
  ports:
    - {name: grpc, port: 50051, targetPort: grpc, appProtocol: grpc}
    - {name: metrics, port: 9090, targetPort: metrics}

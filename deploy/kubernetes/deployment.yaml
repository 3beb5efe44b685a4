# suspdash on Kubernetes: the image of the Dockerfile, as many pods as the autoscaler
# (hpa.yaml) asks for, behind one Service (service.yaml). Any pod answers any request:
# the dashboard keeps its state in the browser, so the Service needs no session
# affinity. Kubernetes ≥ 1.30 (the preStop sleep). Apply the folder:
#   kubectl apply -f deploy/kubernetes/
# (make test validates these files offline: kubernetes-validate --strict.)
apiVersion: apps/v1
kind: Deployment
metadata:
  name: suspdash
  labels:
    app.kubernetes.io/name: suspdash
spec:
  replicas: 3                   # the autoscaler's minimum; it sets the count from here on
  revisionHistoryLimit: 5
  selector:
    matchLabels:
      app.kubernetes.io/name: suspdash
  strategy:
    type: RollingUpdate
    rollingUpdate:
      maxSurge: 1
      maxUnavailable: 0         # a rollout never takes serving pods away first
  template:
    metadata:
      labels:
        app.kubernetes.io/name: suspdash
    spec:
      automountServiceAccountToken: false   # the app never talks to the API server
      # gunicorn finishes its requests within SUSPDASH_GRACEFUL_TIMEOUT (8 s) of SIGTERM,
      # after the preStop pause below
      terminationGracePeriodSeconds: 20
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001        # the image's user (Dockerfile: APP_UID)
        runAsGroup: 10001
        seccompProfile:
          type: RuntimeDefault
      # spread the pods over nodes, so one node going down leaves the others serving
      topologySpreadConstraints:
        - maxSkew: 1
          topologyKey: kubernetes.io/hostname
          whenUnsatisfiable: ScheduleAnyway
          labelSelector:
            matchLabels:
              app.kubernetes.io/name: suspdash
      containers:
        - name: suspdash
          image: suspdash:latest          # your registry's copy of the built image
          imagePullPolicy: IfNotPresent
          ports:
            - name: http
              containerPort: 8050         # SUSPDASH_PORT (the image's default)
          env:
            # about one worker per core of the CPU limit below, 4 threads each
            - name: SUSPDASH_WORKERS
              value: "2"
            - name: SUSPDASH_THREADS
              value: "4"
            # Basic auth and one session key for every pod, from a Secret named
            # "suspdash" when it exists (kubectl create secret generic suspdash
            # --from-literal=auth-users='alice:...' --from-literal=secret-key="$(openssl
            # rand -hex 32)"); without it: no auth.
            - name: SUSPDASH_AUTH_USERS
              valueFrom:
                secretKeyRef:
                  name: suspdash
                  key: auth-users
                  optional: true
            - name: SUSPDASH_SECRET_KEY
              valueFrom:
                secretKeyRef:
                  name: suspdash
                  key: secret-key
                  optional: true
            # the class rooms, shared by every pod (redis.yaml); unset, each pod keeps
            # its own rooms and a class works only when all its pages reach one pod
            - name: SUSPDASH_REDIS_URL
              value: redis://suspdash-redis:6379/0
            # the Ingress in front (service.yaml) adds the client's address to
            # X-Forwarded-For; "0" if the Service is ever reached without it
            - name: SUSPDASH_PROXIES
              value: "1"
          # A slider callback costs about 6 ms of CPU: one core serves about 20 students
          # dragging without pause with short queues (docs/operations.md). The limit
          # lets the two workers use two cores in a burst.
          resources:
            requests:
              cpu: "1"
              memory: 320Mi           # master + 2 workers: ~220 MB RSS under load
            limits:
              cpu: "2"
              memory: 512Mi
          securityContext:
            allowPrivilegeEscalation: false
            readOnlyRootFilesystem: true
            capabilities:
              drop: ["ALL"]
          # Dash's health endpoint (SUSPDASH_URL_PREFIX + "health"): open even with auth
          startupProbe:
            httpGet:
              path: /health
              port: http
            periodSeconds: 1
            failureThreshold: 60        # the app loads in a few seconds
          readinessProbe:
            httpGet:
              path: /health
              port: http
            periodSeconds: 5
            timeoutSeconds: 2
            failureThreshold: 2
          livenessProbe:
            httpGet:
              path: /health
              port: http
            periodSeconds: 10
            timeoutSeconds: 3
            failureThreshold: 3
          lifecycle:
            preStop:
              # keep serving while the Service stops sending new requests here
              sleep:
                seconds: 5
          volumeMounts:
            # the only place anything is written: gunicorn's worker heartbeat files
            # (/dev/shm when writable, else the temporary directory); the app writes nothing
            - name: tmp
              mountPath: /tmp
      volumes:
        - name: tmp
          emptyDir:
            medium: Memory
            sizeLimit: 16Mi

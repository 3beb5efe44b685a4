# More pods when the pods' CPU passes 60 % of their request: the load at which a
# replica's queues stay short (docs/operations.md, "Sizing"). Needs the metrics server.
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: suspdash
  labels:
    app.kubernetes.io/name: suspdash
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: suspdash
  minReplicas: 3
  maxReplicas: 20                # 20 pods at 0.6 of a core: about 400 students at 6 ms a callback
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 60
  behavior:
    scaleUp:
      stabilizationWindowSeconds: 0     # a class starting to drag: at once
      policies:
        - type: Pods
          value: 4
          periodSeconds: 30
    scaleDown:
      stabilizationWindowSeconds: 300   # not between two exercises of one lecture

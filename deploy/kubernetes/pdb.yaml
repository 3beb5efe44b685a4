# A node drain or a cluster upgrade takes at most one suspdash pod away at a time.
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: suspdash
  labels:
    app.kubernetes.io/name: suspdash
spec:
  maxUnavailable: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: suspdash

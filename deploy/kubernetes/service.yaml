# One address for every suspdash pod; connections spread over the ready ones (no session
# affinity: the state lives in the browser). Put an Ingress (TLS) in front of it.
apiVersion: v1
kind: Service
metadata:
  name: suspdash
  labels:
    app.kubernetes.io/name: suspdash
spec:
  type: ClusterIP
  sessionAffinity: None
  selector:
    app.kubernetes.io/name: suspdash
  ports:
    - name: http
      port: 80
      targetPort: http

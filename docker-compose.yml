# suspdash with Docker Compose (README "Deploy"):
#
#   docker compose up -d --build        # then http://<host>:8050
#   docker compose logs -f              # gunicorn's access and error log
#   docker compose down
#
# Settings come from the environment (or a .env file beside this one); every one
# has a default, so `docker compose up` works with none set. Nothing secret is in
# the image: users come from a mounted file or from the environment at run time.
name: suspdash

services:
  suspdash:
    build:
      context: .
      # args:
      #   BASE: python:3.12-slim   # any Debian-like image with python3 (>= 3.11) and venv
    image: suspdash:latest
    ports:
      # host port → 8050 in the container. On a shared server, SUSPDASH_PUBLISH=127.0.0.1:8050
      # keeps it on loopback, for a TLS reverse proxy on the same host to publish.
      - "${SUSPDASH_PUBLISH:-8050}:8050"
    restart: unless-stopped
    environment:
      # gunicorn (gunicorn.conf.py)
      SUSPDASH_WORKERS: ${SUSPDASH_WORKERS:-2}       # processes: about one per core
      SUSPDASH_THREADS: ${SUSPDASH_THREADS:-4}       # threads per process
      SUSPDASH_LOG_LEVEL: ${SUSPDASH_LOG_LEVEL:-info}  # debug, info, warning, error, critical
      SUSPDASH_ACCESS_LOG: ${SUSPDASH_ACCESS_LOG:-1}   # 0: no line per request
      # SUSPDASH_PORT: "8050"          # port inside the container (change ports: too)
      # SUSPDASH_TIMEOUT: "30"         # s before a stuck worker is restarted
      # SUSPDASH_GRACEFUL_TIMEOUT: "8" # s to finish requests on `docker stop`
      # the app (suspdash/ui/serving.py)
      SUSPDASH_URL_PREFIX: ${SUSPDASH_URL_PREFIX:-/}   # e.g. /suspdash/ behind a proxy; health at <prefix>health
      # HTTP Basic authentication, off unless users are given (the health endpoint stays
      # open). Either "user:password,user2:password2" (werkzeug hashes such as
      # user:scrypt:... accepted; single-quote them in a .env file) ...
      SUSPDASH_AUTH_USERS: ${SUSPDASH_AUTH_USERS:-}
      # ... or a file of user:password lines: uncomment this and the two `secrets:` below.
      # SUSPDASH_AUTH_FILE: /run/secrets/suspdash-users
      # Signs the login session cookie; random at each start when empty. Set one value
      # (e.g. `openssl rand -hex 32`) when several replicas serve the same users.
      SUSPDASH_SECRET_KEY: ${SUSPDASH_SECRET_KEY:-}
    # secrets: [suspdash-users]
    healthcheck:
      # Dash's health endpoint, with the standard library (no curl in the image).
      test: ["CMD", "python3", "-c", "import os, urllib.request as u; p = (os.environ.get('SUSPDASH_URL_PREFIX', '/').strip() or '/').rstrip('/') + '/'; r = u.build_opener(u.ProxyHandler({})).open('http://127.0.0.1:%s%shealth' % (os.environ.get('SUSPDASH_PORT', '8050'), p), timeout=4); raise SystemExit(r.status != 200)"]
      interval: 30s
      timeout: 5s
      start_period: 20s
      retries: 3
    # gunicorn finishes its requests on SIGTERM within SUSPDASH_GRACEFUL_TIMEOUT (8 s).
    stop_grace_period: 15s
    # Hardening: nothing is written in the container, no privileges.
    read_only: true
    tmpfs:
      - /tmp
    cap_drop:
      - ALL
    security_opt:
      - no-new-privileges:true

# secrets:
#   suspdash-users:
#     file: ./users.txt      # user:password lines, one a line; keep it out of git

# Several replicas behind nginx (no sticky sessions: the state lives in the browser):
# deploy/compose.yaml with the nginx configuration it mounts, deploy/nginx.conf;
# Kubernetes manifests in deploy/kubernetes/ (README "Scaling out").

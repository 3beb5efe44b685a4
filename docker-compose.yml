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

# ---------------------------------------------------------------------------------
# Several replicas behind a reverse proxy (a second example: use it instead of the
# above, e.g. saved as docker-compose.scale.yml: `docker compose -f
# docker-compose.scale.yml up -d`, or `--scale suspdash=4` to change the count).
#
# The dashboard keeps its state in the browser (the URL and a dcc.Store), never in a
# server process: any replica, and any worker in it, can answer any request, so the
# proxy needs NO sticky sessions; plain round-robin is right. Give every replica the
# same SUSPDASH_SECRET_KEY and the same users. Only the proxy publishes a port.
#
# name: suspdash
# services:
#   suspdash:
#     build: .
#     image: suspdash:latest
#     restart: unless-stopped
#     deploy:
#       replicas: 3                        # e.g. cores / SUSPDASH_WORKERS
#     environment:
#       SUSPDASH_WORKERS: "2"
#       SUSPDASH_THREADS: "4"
#       SUSPDASH_URL_PREFIX: /suspdash/    # the proxy passes the path unchanged
#       SUSPDASH_AUTH_FILE: /run/secrets/suspdash-users
#       SUSPDASH_SECRET_KEY: ${SUSPDASH_SECRET_KEY:?set one key for all replicas}
#     secrets: [suspdash-users]
#     read_only: true
#     tmpfs: [/tmp]
#     cap_drop: [ALL]
#     security_opt: ["no-new-privileges:true"]
#     stop_grace_period: 15s
#   proxy:
#     image: nginx:stable
#     restart: unless-stopped
#     ports: ["80:80"]                     # add 443 and certificates for TLS: Basic auth
#     volumes:                             # sends passwords in clear without it
#       - ./nginx.conf:/etc/nginx/conf.d/default.conf:ro
#     depends_on:
#       suspdash:
#         condition: service_healthy
# secrets:
#   suspdash-users:
#     file: ./users.txt
#
# with nginx.conf (Docker's DNS gives nginx every replica's address; it balances them):
#
#   upstream suspdash { server suspdash:8050; keepalive 16; }
#   server {
#     listen 80;
#     location /suspdash/ {
#       proxy_pass http://suspdash;        # no URI part: /suspdash/... is passed as is
#       proxy_http_version 1.1;
#       proxy_set_header Connection "";
#       proxy_set_header Host $host;
#       proxy_set_header X-Forwarded-For $proxy_add_x_forwarded_for;
#       proxy_set_header X-Forwarded-Proto $scheme;
#     }
#   }

# suspdash: N replicas behind nginx (README "Scaling out"):
#
#   docker compose -f deploy/compose.yaml up -d --build     # http://<host>:8050
#   SUSPDASH_REPLICAS=4 docker compose -f deploy/compose.yaml up -d
#   docker compose -f deploy/compose.yaml logs -f proxy      # one line a request, with
#                                                            # the replica that answered
#
# nginx (nginx.conf beside this file, mounted as its whole configuration) balances the
# replicas round-robin with no sticky sessions: the dashboard keeps its state in the
# browser. It learns the replicas' addresses from Docker's DNS when it starts: after
# changing their number (--scale, SUSPDASH_REPLICAS), restart the proxy too
# (`docker compose -f deploy/compose.yaml restart proxy`).
# bench/scale.py and tests/test_scale.py run this same nginx.conf against 3 local
# replicas (ports and paths adapted), one of them killed under load and restarted.
name: suspdash-replicas

services:
  suspdash:
    build:
      context: ..
      # args:
      #   BASE: python:3.12-slim   # any Debian-like image with python3 (>= 3.11) and venv
    image: suspdash:latest
    restart: unless-stopped
    deploy:
      replicas: ${SUSPDASH_REPLICAS:-3}     # e.g. cores / SUSPDASH_WORKERS
    # no ports: only the proxy is published
    environment:
      SUSPDASH_WORKERS: ${SUSPDASH_WORKERS:-2}
      SUSPDASH_THREADS: ${SUSPDASH_THREADS:-4}
      SUSPDASH_LOG_LEVEL: ${SUSPDASH_LOG_LEVEL:-info}
      SUSPDASH_ACCESS_LOG: ${SUSPDASH_ACCESS_LOG:-0}   # the proxy logs every request
      SUSPDASH_URL_PREFIX: ${SUSPDASH_URL_PREFIX:-/}   # nginx passes the path unchanged
      SUSPDASH_PROXIES: "1"      # nginx in front: the client's address from X-Forwarded-For
      # Basic auth (off unless users are given): the same users for every replica ...
      SUSPDASH_AUTH_USERS: ${SUSPDASH_AUTH_USERS:-}
      # ... or from a file: uncomment this and the two `secrets:` below.
      # SUSPDASH_AUTH_FILE: /run/secrets/suspdash-users
      # One key for every replica, else a login made on one is refused by the others.
      SUSPDASH_SECRET_KEY: ${SUSPDASH_SECRET_KEY:-}
      # The class rooms, shared by every replica (the redis service below).
      SUSPDASH_REDIS_URL: ${SUSPDASH_REDIS_URL:-redis://redis:6379/0}
    # secrets: [suspdash-users]
    healthcheck:
      # Dash's health endpoint, with the standard library (no curl in the image).
      test: ["CMD", "python3", "-c", "import os, urllib.request as u; p = (os.environ.get('SUSPDASH_URL_PREFIX', '/').strip() or '/').rstrip('/') + '/'; r = u.build_opener(u.ProxyHandler({})).open('http://127.0.0.1:%s%shealth' % (os.environ.get('SUSPDASH_PORT', '8050'), p), timeout=4); raise SystemExit(r.status != 200)"]
      interval: 30s
      timeout: 5s
      start_period: 20s
      start_interval: 2s
      retries: 3
    stop_grace_period: 15s     # gunicorn's graceful timeout (8 s) fits inside
    read_only: true
    tmpfs:
      - /tmp
    cap_drop:
      - ALL
    security_opt:
      - no-new-privileges:true

  # The class rooms' store: nothing on disk (a restart ends the classes in progress; solo
  # use never notices), not published (only the replicas reach it).
  redis:
    image: redis:7
    restart: unless-stopped
    command: ["redis-server", "--save", "", "--appendonly", "no", "--maxmemory", "64mb",
              "--maxmemory-policy", "volatile-ttl"]
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 10s
      timeout: 3s
      retries: 3
    read_only: true
    tmpfs:
      - /data
    cap_drop:
      - ALL
    security_opt:
      - no-new-privileges:true

  proxy:
    image: nginx:stable
    restart: unless-stopped
    depends_on:
      suspdash:
        condition: service_healthy
    ports:
      # host port → nginx's 8080. Add TLS in front (or here) before Basic auth goes
      # over a network: it sends the password with every request.
      - "${SUSPDASH_PUBLISH:-8050}:8080"
    volumes:
      - ./nginx.conf:/etc/nginx/nginx.conf:ro
    environment:
      NGINX_ENTRYPOINT_QUIET_LOGS: "1"
    # nginx's own unprivileged user (uid 101 in the nginx image): no root, no
    # capabilities; it writes only under /tmp (nginx.conf)
    user: "101:101"
    read_only: true
    tmpfs:
      - /tmp
    cap_drop:
      - ALL
    security_opt:
      - no-new-privileges:true
    stop_grace_period: 15s

# secrets:
#   suspdash-users:
#     file: ../users.txt      # user:password lines, one a line; keep it out of git

# suspdash: the Dash dashboard served by gunicorn, as a numeric non-root user.
#
#   docker build -t suspdash .
#   docker run --rm -p 127.0.0.1:8050:8050 suspdash
#
# BASE is any Debian-like image with python3 (>= 3.11) and its venv module.
# CI builds it with podman against a base made locally with debootstrap
# (scripts/container_check.sh: --build-arg BASE=localhost/...).
ARG BASE=python:3.12-slim
FROM ${BASE}

ARG APP_UID=10001

ENV PATH=/opt/venv/bin:$PATH \
    PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    SUSPDASH_BIND_HOST=0.0.0.0 \
    SUSPDASH_PORT=8050 \
    SUSPDASH_PRECOMPRESSED_DIR=/app/.precompressed

# Dependencies first (their layer is reused while requirements.txt is unchanged),
# from binary wheels only: no compiler in the image. pip itself and numpy's own test
# suite (17 MB) are removed afterwards; nothing is cached.
COPY requirements.txt /app/requirements.txt
RUN python3 -m venv /opt/venv \
    && /opt/venv/bin/pip install --no-cache-dir --progress-bar off --only-binary=:all: \
        -r /app/requirements.txt \
    && /opt/venv/bin/pip uninstall --yes pip \
    && find /opt/venv/lib -type d -path '*/site-packages/numpy/*' -name tests -prune -exec rm -rf {} + \
    && groupadd --gid "${APP_UID}" suspdash \
    && useradd --uid "${APP_UID}" --gid "${APP_UID}" --no-create-home \
        --home-dir /nonexistent --shell /usr/sbin/nologin suspdash

# The application only (see .dockerignore), owned by root: the app cannot change its code.
WORKDIR /app
COPY app.py gunicorn.conf.py /app/
COPY suspdash /app/suspdash
COPY assets /app/assets
# The page's scripts at Brotli's highest quality, made once here (suspdash/ui/static.py).
RUN python3 -m suspdash.ui.static /app/.precompressed

USER ${APP_UID}:${APP_UID}
EXPOSE 8050

# Dash's health endpoint (public even with Basic auth on), with the standard library:
# no curl in the image. It follows SUSPDASH_PORT and SUSPDASH_URL_PREFIX.
HEALTHCHECK --interval=30s --timeout=5s --start-period=20s --retries=3 \
    CMD ["python3", "-c", "import os, urllib.request as u; p = (os.environ.get('SUSPDASH_URL_PREFIX', '/').strip() or '/').rstrip('/') + '/'; r = u.build_opener(u.ProxyHandler({})).open('http://127.0.0.1:%s%shealth' % (os.environ.get('SUSPDASH_PORT', '8050'), p), timeout=4); raise SystemExit(r.status != 200)"]

# gunicorn is PID 1 and handles SIGTERM itself: a graceful stop within SUSPDASH_GRACEFUL_TIMEOUT.
CMD ["gunicorn", "--config", "/app/gunicorn.conf.py", "--no-control-socket", "app:server"]

"""The deployment files (deploy/), without starting anything.

- The Kubernetes manifests pass kubernetes-validate --strict (the API's schemas, unknown
  fields refused) for the oldest and the newest version they are meant for, and agree with
  the image: its user, its port, Dash's /health, a read-only root.
- deploy/nginx.conf does what the replicas need (round-robin, POSTs passed on to another
  replica, a short fail_timeout, upstream keep-alive shorter than gunicorn's, the app's
  body limit, a classroom's rate), deploy/compose.yaml mounts it in front of the replicas
  it names, and the copy bench/scale.py and tests/test_scale.py run differs from it in
  ports and paths only (checked with a tokenizer of this file's own).
"""

from __future__ import annotations

import json
import re
import runpy
import subprocess
import sys
from pathlib import Path
from urllib.parse import urlsplit

import pytest
import yaml

from harness import nginx
from suspdash.ui.serving import MAX_BODY_BYTES

ROOT = Path(__file__).resolve().parents[1]
DEPLOY = ROOT / "deploy"
MANIFESTS = sorted((DEPLOY / "kubernetes").glob("*.yaml"))
#: the oldest Kubernetes with the preStop sleep action, and the newest the validator knows
K8S_VERSIONS = ("1.30.0", "1.37.0")
CLASSROOM = 100 * 5          # [req/s] 100 students behind one address, 5 callbacks/s each


def dockerfile() -> str:
    return (ROOT / "Dockerfile").read_text().replace("\\\n", " ")


def gunicorn_conf() -> dict:
    return runpy.run_path(str(ROOT / "gunicorn.conf.py"))


# ------------------------------------------------------------------------------ Kubernetes

def validate(paths, version: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "kubernetes_validate", "--strict", "--quiet",
                           "-k", version, *map(str, paths)],
                          capture_output=True, text=True, timeout=300, check=False)


def manifests(redis: bool = False) -> dict:
    """kind → the app's resource, one of each (``redis``: the rooms' store's, redis.yaml)."""
    out = {}
    for path in MANIFESTS:
        if (path.name == "redis.yaml") != redis:
            continue
        for doc in yaml.safe_load_all(path.read_text()):
            assert doc["kind"] not in out, f"two {doc['kind']}s"
            out[doc["kind"]] = doc
    return out


@pytest.mark.parametrize("version", K8S_VERSIONS)
def test_the_manifests_pass_strict_schema_validation(version):
    assert {p.name for p in MANIFESTS} >= {"deployment.yaml", "service.yaml", "hpa.yaml",
                                           "pdb.yaml", "redis.yaml"}
    result = validate(MANIFESTS, version)
    assert result.returncode == 0, result.stdout + result.stderr


def test_strict_validation_refuses_a_misspelt_field(tmp_path):
    """The validation can fail: a probe under a wrong name is an unknown field."""
    doc = manifests()["Deployment"]
    container = doc["spec"]["template"]["spec"]["containers"][0]
    container["readinessProbes"] = container.pop("readinessProbe")
    bad = tmp_path / "deployment.yaml"
    bad.write_text(yaml.safe_dump(doc))
    result = validate([bad], K8S_VERSIONS[-1])
    assert result.returncode != 0 and "readinessProbes" in result.stdout + result.stderr, result


def test_the_deployment_runs_the_image_as_its_user_read_only_with_probes_on_health():
    pod = manifests()["Deployment"]["spec"]["template"]["spec"]
    (container,) = pod["containers"]
    uid = int(re.search(r"^ARG APP_UID=(\d+)$", dockerfile(), re.M).group(1))
    assert pod["securityContext"]["runAsNonRoot"] is True
    assert pod["securityContext"]["runAsUser"] == uid
    security = container["securityContext"]
    assert security["readOnlyRootFilesystem"] is True
    assert security["allowPrivilegeEscalation"] is False
    assert security["capabilities"]["drop"] == ["ALL"]
    # the one writable place: /tmp, an emptyDir
    volumes = {v["name"]: v for v in pod["volumes"]}
    assert [(m["mountPath"], "emptyDir" in volumes[m["name"]])
            for m in container["volumeMounts"]] == [("/tmp", True)]
    # the image's port; Dash's health endpoint on it
    (port,) = container["ports"]
    expose = int(re.search(r"^EXPOSE (\d+)$", dockerfile(), re.M).group(1))
    assert port["containerPort"] == expose == 8050
    for probe in ("startupProbe", "readinessProbe", "livenessProbe"):
        assert container[probe]["httpGet"] == {"path": "/health", "port": port["name"]}, probe
    resources = container["resources"]
    assert set(resources["requests"]) == set(resources["limits"]) == {"cpu", "memory"}
    # SIGTERM comes after the preStop pause; gunicorn then needs its graceful timeout
    pause = container["lifecycle"]["preStop"]["sleep"]["seconds"]
    assert pod["terminationGracePeriodSeconds"] > pause + gunicorn_conf()["graceful_timeout"]


def test_the_service_autoscaler_and_budget_point_at_the_deployment():
    kinds = manifests()
    deployment = kinds["Deployment"]
    labels = deployment["spec"]["template"]["metadata"]["labels"]
    assert deployment["spec"]["selector"]["matchLabels"].items() <= labels.items()
    service = kinds["Service"]["spec"]
    assert service["selector"].items() <= labels.items()
    assert service.get("sessionAffinity", "None") == "None"     # the state is in the browser
    port_names = {p["name"] for p in deployment["spec"]["template"]["spec"]["containers"][0]
                  ["ports"]}
    assert {p["targetPort"] for p in service["ports"]} <= port_names
    hpa = kinds["HorizontalPodAutoscaler"]
    assert hpa["apiVersion"] == "autoscaling/v2"
    assert hpa["spec"]["scaleTargetRef"] == {"apiVersion": "apps/v1", "kind": "Deployment",
                                             "name": deployment["metadata"]["name"]}
    (metric,) = hpa["spec"]["metrics"]
    assert metric["resource"]["name"] == "cpu"
    assert metric["resource"]["target"]["type"] == "Utilization"
    assert 2 <= hpa["spec"]["minReplicas"] <= hpa["spec"]["maxReplicas"]
    pdb = kinds["PodDisruptionBudget"]["spec"]
    assert pdb["selector"]["matchLabels"].items() <= labels.items()
    assert pdb["maxUnavailable"] < hpa["spec"]["minReplicas"]   # a drain leaves some serving


def test_every_pod_reaches_one_redis_that_keeps_nothing_on_disk():
    app = manifests()["Deployment"]["spec"]["template"]["spec"]["containers"][0]
    url = urlsplit({e["name"]: e.get("value") for e in app["env"]}["SUSPDASH_REDIS_URL"])
    kinds = manifests(redis=True)
    assert set(kinds) == {"Deployment", "Service"}
    service, deployment = kinds["Service"], kinds["Deployment"]
    assert url.scheme == "redis" and url.hostname == service["metadata"]["name"]
    (port,) = service["spec"]["ports"]
    assert url.port == port["port"]
    pod = deployment["spec"]["template"]
    assert service["spec"]["selector"].items() <= pod["metadata"]["labels"].items()
    assert deployment["spec"]["selector"]["matchLabels"].items() <= \
        pod["metadata"]["labels"].items()
    (redis,) = pod["spec"]["containers"]
    assert port["targetPort"] in {p["name"] for p in redis["ports"]}
    args = redis["args"]
    assert args[args.index("--save") + 1] == "" and args[args.index("--appendonly") + 1] == "no"
    assert pod["spec"]["securityContext"]["runAsNonRoot"] is True
    assert redis["securityContext"]["readOnlyRootFilesystem"] is True
    assert redis["securityContext"]["capabilities"]["drop"] == ["ALL"]
    # the labels of the store are not the app's: the app's Service never sends it requests
    app_selector = manifests()["Service"]["spec"]["selector"]
    assert not app_selector.items() <= pod["metadata"]["labels"].items()


# ----------------------------------------------------------------------------------- nginx

def directives(text: str) -> list[tuple[tuple[str, ...], str, tuple[str, ...]]]:
    """(enclosing blocks, name, parameters) of every directive of an nginx config, in
    order; a block's own line is a directive too (``("http",), "upstream", ("x",)``)."""
    tokens = re.findall(r"""'[^']*'|"[^"]*"|#[^\n]*|[;{}]|[^\s;{}'"#]+""", text)
    out, blocks, words = [], [], []
    for token in tokens:
        if token.startswith("#"):
            continue
        if token in (";", "{"):
            out.append((tuple(blocks), words[0], tuple(words[1:])))
            if token == "{":
                blocks.append(" ".join(words))
            words = []
        elif token == "}":
            blocks.pop()
        else:
            words.append(token)
    assert not blocks and not words, "unbalanced config"
    return out


def shipped() -> list:
    return directives(nginx.SHIPPED.read_text())


def one(found: list, name: str, blocks: tuple | None = None) -> tuple[str, ...]:
    hits = [args for b, n, args in found if n == name and (blocks is None or b == blocks)]
    assert len(hits) == 1, (name, hits)
    return hits[0]


def seconds(value: str) -> float:
    number, unit = re.fullmatch(r"(\d+)(ms|s|m)?", value).groups()
    return int(number) * {"ms": 0.001, "s": 1, "m": 60, None: 1}[unit]


def test_nginx_balances_round_robin_and_passes_callbacks_on_to_another_replica():
    found = shipped()
    (upstream,) = [args[0] for blocks, name, args in found if name == "upstream"]
    inside = [(name, args) for blocks, name, args in found if blocks[-1:] == (
        f"upstream {upstream}",)]
    names = {name for name, _ in inside}
    assert not names & {"ip_hash", "hash", "sticky", "least_conn", "random"}   # round-robin
    (server,) = [args for name, args in inside if name == "server"]
    params = dict(p.split("=", 1) for p in server[1:])
    assert int(params["max_fails"]) >= 1 and seconds(params["fail_timeout"]) <= 5
    # nginx drops an idle connection before gunicorn would close it under a new request
    assert "keepalive" in names
    (timeout,) = [args for name, args in inside if name == "keepalive_timeout"]
    assert seconds(timeout[0]) < gunicorn_conf()["keepalive"]

    location = ("http", "server", "location /")
    assert one(found, "proxy_pass", location) == (f"http://{upstream}",)
    assert one(found, "proxy_http_version", location) == ("1.1",)
    assert ("Connection", '""') in [args for b, n, args in found if n == "proxy_set_header"]
    assert set(one(found, "proxy_next_upstream", location)) == {
        "error", "timeout", "http_502", "http_503", "non_idempotent"}


def test_nginx_limits_bodies_like_the_app_and_rates_like_a_classroom():
    found = shipped()
    size = one(found, "client_max_body_size")[0]
    assert int(size.rstrip("k")) * 1024 == MAX_BODY_BYTES
    zone = one(found, "limit_req_zone", ("http",))
    assert zone[0] == "$binary_remote_addr"      # per client address
    name = re.fullmatch(r"zone=(\w+):\w+", zone[1]).group(1)
    rate = int(re.fullmatch(r"rate=(\d+)r/s", zone[2]).group(1))
    assert rate >= CLASSROOM
    limit = one(found, "limit_req", ("http", "server", "location /"))
    assert limit[0] == f"zone={name}"
    assert int(dict(p.split("=") for p in limit if "=" in p)["burst"]) >= 100 * 20  # page opens


def test_the_scale_test_runs_the_shipped_config_changed_in_ports_and_paths_only(tmp_path):
    ports = [41001, 41002, 41003]
    adapted = directives(nginx.adapt(nginx.SHIPPED.read_text(), listen=41000, upstreams=ports,
                                     run_dir=tmp_path))
    expected = []   # the shipped directives, the upstream's server once per replica
    for blocks, name, args in shipped():
        upstream = name == "server" and blocks[-1].startswith("upstream ")
        expected.extend([(blocks, name, args)] * (len(ports) if upstream else 1))
    assert len(adapted) == len(expected)
    changed, servers = set(), []
    for (blocks, name, args), (blocks2, name2, args2) in zip(expected, adapted, strict=True):
        assert (blocks2, name2) == (blocks, name)
        if args2 == args:
            continue
        changed.add(name)
        assert args2[1:] == args[1:], (name, args, args2)   # only the first parameter
        if name == "listen":
            assert args2[0] == "127.0.0.1:41000"
        elif name == "server":
            servers.append(args2[0])
        else:            # a path nginx writes, moved into the run directory
            assert args[0].startswith("/") and args2[0].startswith(f"{tmp_path}/"), args2
    assert servers == [f"127.0.0.1:{p}" for p in ports]
    assert {"listen", "server", "pid", "error_log", "access_log"} <= changed


def test_adapt_refuses_a_config_it_cannot_adapt(tmp_path):
    text = nginx.SHIPPED.read_text()
    with pytest.raises(nginx.NginxError, match="listen"):
        nginx.adapt(re.sub(r"^\s*listen .*$", "", text, flags=re.M), listen=1,
                    upstreams=[2], run_dir=tmp_path)
    with pytest.raises(nginx.NginxError, match="/var/log"):
        nginx.adapt(text.replace("/dev/stdout", "/var/log/nginx/access.log"), listen=1,
                    upstreams=[2], run_dir=tmp_path)


def test_the_access_log_format_is_read_back():
    line = ('127.0.0.1 [1970-01-02T00:00:00+00:00] 86400.123 "POST /_dash-update-component'
            '?endId=x HTTP/1.1" 200 3021 rt=0.012 upstream=127.0.0.1:1, 127.0.0.1:2 '
            'us=502, 200 ut=0.001, 0.011 cache=MISS')
    (got,) = nginx.access_log(line)
    assert (got.msec, got.method, got.status, got.cache) == (86400.123, "POST", 200, "MISS")
    assert got.began == pytest.approx(86400.111)          # $msec less $request_time
    assert got.upstreams == ("127.0.0.1:1", "127.0.0.1:2")
    assert got.answered_by == "127.0.0.1:2" and got.upstream_statuses == ("502", "200")
    # each replica's attempt, back from the end: the first for 1 ms, then the second
    assert got.upstream_times == (0.001, 0.011)
    (a1, start1, end1), (a2, start2, end2) = got.attempts()
    assert (a1, a2) == ("127.0.0.1:1", "127.0.0.1:2") and end2 == got.msec
    assert end1 == start2 == pytest.approx(got.msec - 0.011)
    assert start1 == pytest.approx(got.msec - 0.012)
    # a shared answer nginx gave itself: no replica tried
    (hit,) = nginx.access_log('127.0.0.1 [1970-01-02T00:00:00+00:00] 86400.5 "GET /_class/A'
                              '?at=1 HTTP/1.1" 200 175 rt=0.000 upstream=- us=- ut=- cache=HIT')
    assert hit.upstreams == () and hit.answered_by is None and hit.cache == "HIT"
    with pytest.raises(nginx.NginxError):
        nginx.access_log("127.0.0.1 - - [02/Jan/1970] \"GET / HTTP/1.1\" 200 12")
    # the shipped format has what this reads
    fmt = " ".join(one(shipped(), "log_format")[1:])
    for var in ("$msec", '"$request"', "$status", "upstream=$upstream_addr",
                "us=$upstream_status", "ut=$upstream_response_time",
                "cache=$upstream_cache_status"):
        assert var in fmt, var


# --------------------------------------------------------------------------------- compose

def test_compose_mounts_the_shipped_nginx_conf_in_front_of_the_replicas_it_names():
    compose = yaml.safe_load((DEPLOY / "compose.yaml").read_text())
    app, proxy = compose["services"]["suspdash"], compose["services"]["proxy"]
    assert (DEPLOY / app["build"]["context"]).resolve() == ROOT
    (mount,) = proxy["volumes"]
    source, target, mode = mount.split(":")
    assert (DEPLOY / source).resolve() == nginx.SHIPPED and target == "/etc/nginx/nginx.conf"
    assert mode == "ro"
    # nginx's upstream is the app service at the image's port; only the proxy is published
    found = shipped()
    (upstream,) = [args for blocks, name, args in found
                   if name == "server" and blocks[-1].startswith("upstream ")]
    assert upstream[0] == "suspdash:8050"
    assert "ports" not in app
    (published,) = proxy["ports"]
    assert published.rsplit(":", 1)[1] == one(found, "listen")[0] == "8080"
    assert int(re.fullmatch(r"\$\{SUSPDASH_REPLICAS:-(\d+)\}", app["deploy"]["replicas"])
               .group(1)) >= 2
    # both read-only, no capabilities; nginx writes only where its tmpfs is
    for service in (app, proxy):
        assert service["read_only"] is True and service["cap_drop"] == ["ALL"]
        assert service["tmpfs"] == ["/tmp"]
    for name in nginx.PATH_DIRECTIVES:
        path = one(found, name)[0]
        assert path.startswith("/tmp/") or path in ("/dev/stdout", "/dev/stderr"), (name, path)
    # the replicas' health check is the image's own
    cmd = re.search(r"^HEALTHCHECK .* CMD (\[.*\])$", dockerfile(), re.M).group(1)
    assert app["healthcheck"]["test"] == ["CMD", *json.loads(cmd)]


def test_compose_gives_the_replicas_one_redis_for_the_class_rooms():
    services = yaml.safe_load((DEPLOY / "compose.yaml").read_text())["services"]
    app, redis = services["suspdash"], services["redis"]
    url = re.fullmatch(r"\$\{SUSPDASH_REDIS_URL:-(.+)\}", app["environment"]["SUSPDASH_REDIS_URL"])
    assert urlsplit(url.group(1)).hostname == "redis"
    command = redis["command"]
    assert command[command.index("--save") + 1] == ""
    assert command[command.index("--appendonly") + 1] == "no"
    assert "ports" not in redis                    # only the replicas reach it
    assert redis["read_only"] is True and redis["cap_drop"] == ["ALL"]

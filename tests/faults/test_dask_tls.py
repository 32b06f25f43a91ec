"""Issue 16: ``--dask tls://ADDRESS`` with certificate files (``--tls-ca-file``, ``--tls-cert``,
``--tls-key``, passed to ``distributed``'s ``Security``), against a TLS scheduler on loopback.
The certificate is a self-signed one made by the ``openssl`` command (part of Debian's base
system, through ca-certificates), acting as CA and as every party's certificate."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from hyperfan.cli.main import main
from conftest import require_peer
from optional_packages import require_module

ROOT = Path(__file__).resolve().parents[2]
TETRAHEDRON = str(ROOT / "examples" / "tetrahedron.json")


@pytest.fixture
def certificate(tmp_path):
    require_module("distributed", "pip install -e '.[scale]'")
    openssl = require_peer("openssl")
    cert, key = tmp_path / "cert.pem", tmp_path / "key.pem"
    subprocess.run([openssl, "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-keyout", str(key), "-out", str(cert),
                    "-days", "1", "-subj", "/CN=dask-internal"], check=True, capture_output=True)
    return str(cert), str(key)


def test_a_tls_scheduler_through_certificate_files(certificate, capsys):
    from distributed import LocalCluster
    from distributed.security import Security

    cert, key = certificate
    roles = {f"tls_{role}_{kind}": path for role in ("scheduler", "worker", "client") for kind, path in (("cert", cert), ("key", key))}
    security = Security(tls_ca_file=cert, require_encryption=True, **roles)
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False, protocol="tls://", security=security,
                      dashboard_address=None) as cluster:
        assert cluster.scheduler_address.startswith("tls://127.0.0.1")
        status = main(["fan", TETRAHEDRON, "--dask", cluster.scheduler_address, "--tls-ca-file", cert,
                       "--tls-cert", cert, "--tls-key", key, "--quiet"])
        out, err = capsys.readouterr()
    assert status == 0, err
    assert "42 132 138 47" in out and "dask, 1 workers" in out


@pytest.mark.parametrize(
    "options, message",
    [
        (["--tls-cert", "c.pem"], "go with --dask tls://ADDRESS"),
        (["--dask", "--tls-cert", "c.pem"], "go with --dask tls://ADDRESS"),
        (["--dask", "tls://127.0.0.1:1", "--tls-ca-file", "missing.pem"], "needs --tls-cert too"),
        (["--dask", "tls://127.0.0.1:1", "--tls-ca-file", "missing.pem", "--tls-cert", "c", "--tls-key", "k"], "cannot read missing.pem"),
    ],
)
def test_tls_options_misused_are_input_errors(options, message, capsys):
    require_module("distributed", "pip install -e '.[scale]'")
    status = main(["fan", TETRAHEDRON, *options, "--quiet"])
    err = capsys.readouterr().err
    assert status == 2 and message in err

"""Issue 16: ``--dask`` over TLS, on loopback only: the embedded cluster with a temporary
certificate (``--dask-tls``), and a TLS scheduler reached with certificate files
(``--tls-ca-file``, ``--tls-cert``, ``--tls-key``)."""

from __future__ import annotations

from pathlib import Path

import pytest

from hyperfan.cli.main import main

ROOT = Path(__file__).resolve().parents[2]
TETRAHEDRON = str(ROOT / "examples" / "tetrahedron.json")


@pytest.fixture
def distributed():
    from tests.optional_packages import require_module  # skips on a developer's machine, fails under CI

    return require_module("distributed", "pip install -e '.[scale]'")


def test_the_embedded_cluster_over_tls(distributed, capsys):
    status = main(["fan", TETRAHEDRON, "--dask", "--jobs", "1", "--dask-tls", "--quiet"])
    out, err = capsys.readouterr()
    assert status == 0, err
    assert "42 132 138 47" in out and "dask, 1 workers" in out


def test_a_tls_scheduler_through_certificate_files(distributed, tmp_path, capsys):
    from distributed import LocalCluster
    from distributed.security import Security

    security = Security.temporary()  # one self-signed pair for every role, as PEM text
    files = {}
    for name, pem in (("ca", security.tls_ca_file), ("cert", security.tls_client_cert), ("key", security.tls_client_key)):
        files[name] = tmp_path / f"{name}.pem"
        files[name].write_text(pem)
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False, protocol="tls://", security=security,
                      dashboard_address=None) as cluster:
        assert cluster.scheduler_address.startswith("tls://127.0.0.1")
        status = main(["fan", TETRAHEDRON, "--dask", cluster.scheduler_address, "--tls-ca-file", str(files["ca"]),
                       "--tls-cert", str(files["cert"]), "--tls-key", str(files["key"]), "--quiet"])
        out, err = capsys.readouterr()
    assert status == 0, err
    assert "42 132 138 47" in out


@pytest.mark.parametrize(
    "options, message",
    [
        (["--dask-tls"], "go with --dask"),
        (["--tls-cert", "c.pem"], "go with --dask"),
        (["--dask", "tcp://127.0.0.1:1", "--dask-tls"], "for the embedded cluster"),
        (["--dask", "tls://127.0.0.1:1", "--tls-ca-file", "missing.pem"], "needs --tls-cert too"),
        (["--dask", "tls://127.0.0.1:1", "--tls-ca-file", "missing.pem", "--tls-cert", "c", "--tls-key", "k"], "cannot read missing.pem"),
    ],
)
def test_tls_options_misused_are_input_errors(distributed, options, message, capsys):
    status = main(["fan", TETRAHEDRON, *options, "--quiet"])
    err = capsys.readouterr().err
    assert status == 2 and message in err

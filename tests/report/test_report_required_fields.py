"""A calibration that lacks what its certificate must state is refused, naming the field —
never printed with a placeholder. Each case takes one field away from the demo session's
real calibration.json."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
from calibration_fixture import DEMO, calibration_doc

from app.cli import main
from app.core.calibration import Calibration
from app.core.errors import SessionError
from app.core.session import read_session, write_session
from app.registry import Registry
from app.report.certificate import write_certificate
from app.report.facts import CertificateDataError

#: (what is taken away, the JSON path the error must name); the codec (Calibration.from_json)
#: needs the first two, the rest only the certificate: calibration.json without them still
#: reads and registers, and the certificate is refused
CODEC = [(("uncertainty",), "uncertainty"), (("verification",), "verification")]
CERTIFICATE = [
    (("probe", "serial"), "probe.serial"),
    (("probe", "model"), "probe.model"),
    (("session", "operator"), "session.operator"),
    (("session", "started_utc"), "session.started_utc"),
    (("session", "positions"), "session.positions"),
    (("session", "file"), "session.file"),
    (("session", "site"), "session.site"),
    (("created_utc",), "created_utc"),
    (("session_sha256",), "session_sha256"),
    (("uncertainty", "by_zenith"), "uncertainty.by_zenith"),
    (("uncertainty", "components"), "uncertainty.components"),
    (("uncertainty", "stand_profile"), "uncertainty.stand_profile"),
    (("uncertainty", "azimuth_offset_deg"), "uncertainty.azimuth_offset_deg"),
    (("verification", 0, "error_uncertainty"), "verification[0].error_uncertainty.zenith_deg"),
]
REQUIRED = CODEC + CERTIFICATE
CERTIFICATE_ONLY = {named for _, named in CERTIFICATE}
IDS = [named for _, named in REQUIRED]


def _without(doc: dict, path: tuple) -> dict:
    node = doc
    for key in path[:-1]:
        node = node[key]
    del node[path[-1]]
    return doc


@pytest.mark.parametrize("path,named", REQUIRED, ids=IDS)
def test_a_missing_required_field_is_an_error_naming_it(tmp_path: Path, path: tuple, named: str) -> None:
    file = tmp_path / "calibration.json"
    pdf = tmp_path / "certificate.pdf"
    with pytest.raises(SessionError) as err:
        write_certificate(Calibration.from_json(_without(calibration_doc(), path), str(file)), pdf, source=str(file))
    e = err.value
    assert e.path == named and e.file == str(file) and e.exit_code == 2
    assert f"{file}: {named}: " in str(e) and "\n" not in str(e)
    assert isinstance(e, CertificateDataError) == (named in CERTIFICATE_ONLY)
    assert not pdf.exists() and not list(tmp_path.iterdir())


@pytest.fixture(scope="module")
def exported(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The demo session solved into a folder as `inclical solve` leaves it (draft certificate)."""
    from app.export import export, solve_file

    out = tmp_path_factory.mktemp("exported") / "out"
    assert export(solve_file(DEMO), out) == 0
    shutil.copyfile(DEMO, out / "session.json")  # what the registry keeps beside it
    return out


@pytest.mark.parametrize("path,named", REQUIRED, ids=IDS)
def test_registering_and_approving_say_which_field_is_missing(
    exported: Path, tmp_path: Path, capsys, path: tuple, named: str
) -> None:
    """`registry sync` reads calibration.json by its codec; `review --approve` renders the
    final certificate. Whichever step meets the missing field exits 2 with one line naming
    the file and the field, and nothing is approved."""
    folder = tmp_path / "out"
    shutil.copytree(exported, folder)
    cal_file = folder / "calibration.json"
    cal_file.write_text(json.dumps(_without(json.loads(cal_file.read_text()), path), indent=1), encoding="utf-8")
    draft = (folder / "certificate.pdf").read_bytes()
    url = f"sqlite:///{tmp_path / 'registry.sqlite'}"
    code = main(["registry", "sync", str(folder), "--registry", url])
    if named in CERTIFICATE_ONLY:
        assert code == 0, capsys.readouterr().err
        capsys.readouterr()
        code = main(["review", str(folder), "--approve", "--by", "A. Petrova", "--registry", url])
    err = capsys.readouterr().err.strip()
    assert code == 2
    assert f"{cal_file}: {named}: " in err and len(err.splitlines()) == 1, err
    assert (folder / "certificate.pdf").read_bytes() == draft
    with Registry(url) as r:
        assert all(row["status"] == "pending" and row["certificate"] is None for row in r.list_rows())


def test_solving_a_session_without_operator_writes_no_certificate_and_says_why(tmp_path: Path, capsys) -> None:
    """The solve-to-certificate path: the certificate names who calibrated; a session
    without an operator is solved, but nothing is written and the field is named."""
    session = read_session(DEMO)
    session.operator = ""
    src = tmp_path / "no-operator.session.json"
    write_session(session, src)
    out = tmp_path / "out"
    code = main(["solve", str(src), "-o", str(out), "--registry", f"sqlite:///{tmp_path / 'r.sqlite'}"])
    err = capsys.readouterr().err
    assert code == 2
    assert f"{out / 'calibration.json'}: session.operator: empty" in err
    assert not (out / "certificate.pdf").exists() and not (out / "calibration.json").exists()

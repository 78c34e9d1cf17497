"""Register, approve, reject, re-issue on both databases; numbers; where the registry is."""

from __future__ import annotations

import dataclasses
import json

import pytest
from calibration_fixture import DEMO, calibration_doc

from app.core.session import read_session
from app.registry import Registry, RegistryError
from app.registry.folder import CalibrationFolder
from app.registry.records import Registration
from app.registry.review import register_folder


def _reg(n: int, serial: str = "0421", model: str = "BI-33") -> Registration:
    """The demo session's real calibration as probe `serial` calibrated on day n: distinct bytes."""
    doc = {
        **calibration_doc(),
        "probe": {"model": model, "serial": serial},
        "created_utc": f"2026-12-{10 + n:02d}T08:00:00Z",
    }
    session = dataclasses.replace(read_session(DEMO), operator="Ivanov", site={"name": "Stand 2"})
    return Registration.from_bytes(
        json.dumps(doc).encode(), f"session {n}".encode(), session, f"/lab/{n}", "session.json"
    )


def test_registering_the_same_bytes_twice_keeps_one_pending_record(registry_url: str) -> None:
    with Registry(registry_url) as r:
        first, new1 = r.register(_reg(1))
        again, new2 = r.register(_reg(1))
        assert (new1, new2) == (True, False) and first.id == again.id
        rows = r.list_rows()
    assert len(rows) == 1 and rows[0]["status"] == "pending" and rows[0]["certificate"] is None


def test_approvals_get_increasing_numbers_and_approving_again_changes_nothing(registry_url: str) -> None:
    with Registry(registry_url) as r:
        for n in (1, 2, 3):
            r.register(_reg(n))
        c1, issued1 = r.approve(_reg(1).calibration_sha256, "Petrov", "ok")
        c3, _ = r.approve(_reg(3).calibration_sha256, "Petrov", None)
        again, issued_again = r.approve(_reg(1).calibration_sha256, "Sidorov", "second time")
        assert issued1 and not issued_again
        assert (c1.label, c3.label, again.label) == ("IC-000001", "IC-000002", "IC-000001")
        assert again.approved_by == "Petrov"  # the first approval stands
        assert [d.decision for d in r.decisions(_reg(1).calibration_sha256)] == ["approve"]


def test_a_rejection_uses_no_number_and_cannot_then_be_approved(registry_url: str) -> None:
    with Registry(registry_url) as r:
        r.register(_reg(1))
        r.register(_reg(2))
        rec = r.reject(_reg(1).calibration_sha256, "Petrov", "toolface mark slipped")
        assert rec.status == "rejected" and rec.certificates == ()
        cert, _ = r.approve(_reg(2).calibration_sha256, "Petrov", None)
        assert cert.label == "IC-000001"
        with pytest.raises(RegistryError, match="rejected"):
            r.approve(_reg(1).calibration_sha256, "Petrov", None)
        d = r.decisions(_reg(1).calibration_sha256)
        assert [(x.decision, x.by, x.comment) for x in d] == [("reject", "Petrov", "toolface mark slipped")]


def test_a_reissue_supersedes_the_old_certificate_and_names_it(registry_url: str) -> None:
    sha = _reg(1).calibration_sha256
    with Registry(registry_url) as r:
        r.register(_reg(1))
        with pytest.raises(RegistryError, match="only an approved"):
            r.reissue(sha, "Petrov", "typo")
        old, _ = r.approve(sha, "Petrov", None)
        new = r.reissue(sha, "Sidorov", "site name misspelt")
        assert (new.label, new.supersedes, new.reason) == ("IC-000002", "IC-000001", "site name misspelt")
        rows = r.list_rows()
        assert [(x["status"], x["certificate"]) for x in rows] == [
            ("superseded", "IC-000001"),
            ("approved", "IC-000002"),
        ]
        assert r.calibration(sha).certificate.label == "IC-000002"
        assert r.list_rows(status="superseded")[0]["certificate"] == old.label
        again, issued = r.approve(sha, "Petrov", None)
        assert (again.label, issued) == ("IC-000002", False)


def test_a_decision_needs_a_name_and_a_rejection_a_comment(registry_url: str) -> None:
    with Registry(registry_url) as r:
        r.register(_reg(1))
        with pytest.raises(RegistryError, match="--by"):
            r.approve(_reg(1).calibration_sha256, " ", None)
        with pytest.raises(RegistryError, match="--comment"):
            r.reject(_reg(1).calibration_sha256, "Petrov", "")
        assert r.calibration(_reg(1).calibration_sha256).status == "pending"


def test_a_render_that_fails_approves_nothing_and_uses_no_number(registry_url: str) -> None:
    def broken(cert, rec):
        raise OSError("disk full")

    with Registry(registry_url) as r:
        r.register(_reg(1))
        with pytest.raises(OSError):
            r.approve(_reg(1).calibration_sha256, "Petrov", None, broken)
        assert r.calibration(_reg(1).calibration_sha256).status == "pending"
        cert, _ = r.approve(_reg(1).calibration_sha256, "Petrov", None)
        assert cert.label == "IC-000001"


def test_list_filters_by_serial_and_status(registry_url: str) -> None:
    with Registry(registry_url) as r:
        r.register(_reg(1, "0421"))
        r.register(_reg(2, "0500"))
        r.approve(_reg(2, "0500").calibration_sha256, "Petrov", None)
        assert [x["serial"] for x in r.list_rows(serial="0500")] == ["0500"]
        assert [x["serial"] for x in r.list_rows(status="pending")] == ["0421"]
        assert r.list_rows(serial="0999") == []


def test_a_real_folder_registers_with_the_hashes_of_its_files(registry_url: str, folder) -> None:
    import hashlib

    with Registry(registry_url) as r:
        rec, new, a = register_folder(r, CalibrationFolder(folder))
    assert new and a.earlier is None
    assert rec.sha256 == hashlib.sha256((folder / "calibration.json").read_bytes()).hexdigest()
    assert rec.session_sha256 == hashlib.sha256((folder / "session.json").read_bytes()).hexdigest()
    assert rec.session_sha256 == json.loads((folder / "calibration.json").read_text())["session_sha256"]
    assert (rec.serial, rec.model, rec.status) == ("0007", "SIM-33", "pending")

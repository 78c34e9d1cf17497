"""Certificate sections of the supervisor's side: approval (or the draft notice), as found /
as left, and drift flags. HTML like sections.py; data from an Issue (issue.py)."""

from __future__ import annotations

from app.core import messages

from .issue import Issue
from .sections import TABLE, _h, _td, _th
from .values import esc, fnum, onum, otext, utc_text

RED = "#b71c1c"


def approval(issue: Issue, s: dict[str, str]) -> str:
    """Printed in the status box: the red draft notice, or who approved it, when, and what it replaces."""
    if issue.draft:
        return (
            f'<p style="font-size: 8.5px; margin-top: 3px;"><span style="font-size: 10px; font-weight: bold; '
            f'color: {RED};">{s["draft_mark"]}.</span>&nbsp; {s["draft_note"]}</p>'
        )
    assert issue.number is not None and issue.approved_by is not None and issue.approved_utc is not None
    line = (
        f"<b>{s['approved_by']}:</b> {esc(issue.approved_by)} · {s['approved_on']} "
        f"{utc_text(issue.approved_utc)} · {s['cert_no']} <b>{esc(issue.number)}</b>"
    )
    if issue.comment:
        line += f" · {esc(issue.comment)}"
    out = f'<p style="font-size: 8.5px; margin-top: 3px;">{line}</p>'
    if issue.supersedes:
        out += (
            f'<p style="font-size: 8.5px; font-weight: bold; margin-top: 2px;">'
            f"{s['reissue_note'].format(old=esc(issue.supersedes), reason=otext(issue.reason, s['not_given']))}</p>"
        )
    return out


def as_found(issue: Issue, s: dict[str, str]) -> str:
    """Verification errors with the earlier coefficients beside those with the new ones."""
    rows = issue.as_found
    if not rows:
        return ""
    z, a = s["zenith"], s["azimuth"]
    head = (
        f"<thead><tr>{_th(s['ver_id'], 'rowspan=2 align=left')}{_th(s['reference'], 'colspan=2')}"
        f"{_th(s['as_found'], 'colspan=2')}{_th(s['as_left'], 'colspan=2')}</tr>"
        f"<tr>{_th(z)}{_th(a)}{_th(z)}{_th(a)}{_th(z)}{_th(a)}</tr></thead>"
    )
    body = []
    for r in rows:
        # rows of app.registry.asfound.as_found: None where an angle or its reference is undefined
        ref, fo, le = r["reference"], r["as_found"], r["as_left"]
        cells = [
            onum(ref["zenith_deg"], s, ".2f", "°"),
            onum(ref["azimuth_deg"], s, ".2f", "°"),
            onum(fo["zenith_deg"], s, "+.3f", "°"),
            onum(fo["azimuth_deg"], s, "+.3f", "°"),
            onum(le["zenith_deg"], s, "+.3f", "°"),
            onum(le["azimuth_deg"], s, "+.3f", "°"),
        ]
        body.append(f"<tr>{_td(esc(r['id']), 'left')}{''.join(_td(c) for c in cells)}</tr>")
    note = s["as_found_note"].format(ref=esc(issue.as_found_from or ""))
    return (
        _h(s["sec_as_found"])
        + TABLE
        + head
        + "".join(body)
        + "</table>"
        + f'<p style="font-size: 7.5px; color: #404040;">{note}</p>'
    )


def quantity(name: str, s: dict[str, str]) -> str:
    """A drift quantity in the certificate's language (core/messages.py, the one table the
    command line's `registry show` words it from too)."""
    return messages.quantity_name(name, s["lang"])


def drift(issue: Issue, model: str, s: dict[str, str]) -> str:
    """The changes since the previous calibration that are beyond the probe model's limits."""
    if not issue.drift_since and not issue.drift_flags:
        return ""
    intro = (
        f'<p style="font-size: 8px; color: #404040;">'
        f"{s['drift_since'].format(ref=esc(issue.drift_since or ''), model=esc(model))}</p>"
    )
    flags = issue.drift_flags
    if not flags:
        return _h(s["sec_drift"]) + intro + f'<p style="font-size: 8.5px;">{s["drift_none"]}</p>'
    head = f"<tr>{_th(s['drift_quantity'], 'align=left')}{_th(s['drift_change'])}{_th(s['drift_limit'])}{_th('')}</tr>"
    body = "".join(
        f"<tr>{_td(esc(quantity(f['quantity'], s)), 'left')}{_td(fnum(f['change'], '+.3g'))}"
        f"{_td(fnum(f['limit'], '.3g'))}"
        f'<td align="center" style="color: {RED}; font-weight: bold;">{s["drift_flagged"]}</td></tr>'
        for f in flags
    )
    return _h(s["sec_drift"]) + intro + TABLE + head + body + "</table>"

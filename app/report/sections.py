"""The certificate's HTML, one function per section, from the typed calibration (facts.py).

QTextDocument understands a subset of HTML 4 / CSS 2; sizes are given in px because the
document is laid out in points (see certificate.py), so 1px here prints as 1pt.
"""

from __future__ import annotations

import re

from app.core import messages
from app.core.model import TriadModel

from .facts import Facts
from .issue import DRAFT, Issue
from .values import date_part, esc, fnum, onum, utc_text

BORDER = "#8a8a8a"
HEAD_BG = "#eef1f5"
TABLE = (
    f'<table width="100%" border="1" cellspacing="0" cellpadding="2" '
    f'style="border-collapse: collapse; border-color: {BORDER}; border-style: solid;">'
)
COEF_TABLE = TABLE.replace("<table ", '<table class="coef" ', 1)
#: applied by certificate.build_document; the coefficient tables are the densest part
STYLESHEET = "table.coef td, table.coef th { font-size: 8px; }"
AXES = ("x", "y", "z")


def _h(text: str) -> str:
    """A section heading: <h3>, so pagination.py keeps it with what follows."""
    return (
        f'<h3 style="font-size: 10.5px; font-weight: bold; color: #1d3557; margin-top: 7px; '
        f'margin-bottom: 3px;">{text}</h3>'
    )


def _page_break(block: str) -> str:
    """The same block starting a new page: results on page 2, figures on page 3, so no
    heading is left alone at the foot of a page whatever the table lengths."""
    return re.sub(r'<(p|h3) style="', r'<\1 style="page-break-before: always; ', block, count=1)


def _th(text: str, extra: str = "") -> str:
    return f'<th style="background-color: {HEAD_BG}; font-weight: bold;" {extra}>{text}</th>'


def _td(text: str, align: str = "right") -> str:
    return f'<td align="{align}">{text}</td>'


def _term_html(name: str) -> str:
    """A nonlinearity term name with its powers as superscripts (v^2 → v²)."""
    return re.sub(r"\^(\d+)", r"<sup>\1</sup>", esc(name))


def certificate_id(f: Facts) -> str:
    """Serial plus calibration date, e.g. 0421-20261213: unique per probe per day."""
    return f"{f.probe.serial}-{date_part(f.created_utc).replace('-', '')}"


def software(f: Facts) -> str:
    """The program that computed the calibration (a reissue shows the original version)."""
    return f"{f.cal.software['name']} {f.cal.software['version']}"


def header(f: Facts, s: dict[str, str], issue: Issue = DRAFT) -> str:
    """Title and the certificate number; a draft shows DRAFT in its place and is not issued
    (the date of issue is the approval's, not the solve's)."""
    number = issue.number
    shown = f'<span style="color: #b71c1c;">{s["draft_number"]}</span>' if number is None else esc(number)
    issued = (
        s["not_issued_head"]
        if issue.draft or issue.approved_utc is None
        else f"{s['issued']}: {utc_text(issue.approved_utc)}"
    )
    return (
        '<table width="100%" cellspacing="0" cellpadding="0" style="border-width: 0;"><tr>'
        f'<td valign="bottom"><p style="font-size: 17px; font-weight: bold; color: #1d3557;">{s["title"]}</p>'
        f'<p style="font-size: 8.5px; color: #404040;">{s["subtitle"]}</p></td>'
        f'<td align="right" valign="bottom"><p style="font-size: 8px; color: #404040;">{s["cert_no"]}</p>'
        f'<p style="font-size: 13px; font-weight: bold;">{shown}</p>'
        f'<p style="font-size: 7.5px; color: #404040;">{s["calibration_id"]} {esc(certificate_id(f))} · '
        f"{issued} · {esc(software(f))}</p>"
        "</td></tr></table><hr/>"
    )


def status(f: Facts, s: dict[str, str], approval: str = "") -> str:
    """The quality-gate result; `approval` (desk_sections.approval) is printed in the same box."""
    ok = f.cal.accepted
    color, bg = ("#1b5e20", "#e8f5e9") if ok else ("#b71c1c", "#fdecea")
    word = s["accepted"] if ok else s["not_accepted"]
    note = s["accepted_note"] if ok else s["not_accepted_note"]
    body = [
        (
            f'<p style="font-size: 8.5px;"><span style="font-size: 13px; font-weight: bold; color: {color};">'
            f"{s['status']}: {word}</span>&nbsp;&nbsp; {note}</p>"
        )
    ]
    if f.cal.gate_failures:
        items = []
        for g in f.cal.gate_failures:
            pos = [esc(p) for p in g.positions]
            where = f" ({s['at_positions']}: <b>{', '.join(pos)}</b>)" if pos else ""
            items.append(
                f"<li><b>{esc(messages.gate_name(g.gate, s['lang']))}</b>: {esc(g.text(s['lang']))}{where}</li>"
            )
        body.append(
            f'<p style="font-size: 8.5px; font-weight: bold; margin-top: 3px; margin-bottom: 0px;">{s["failed_gates"]}:</p>'
            f'<ul style="font-size: 8.5px; margin-top: 1px; margin-bottom: 0px; -qt-list-indent: 1;">{"".join(items)}</ul>'
        )
    return (
        f'<table width="100%" cellspacing="0" cellpadding="5" border="1" style="margin-top: 8px; '
        f'border-collapse: collapse; border-color: {color}; border-style: solid;">'
        f'<tr><td style="background-color: {bg};">{"".join(body)}{approval}</td></tr></table>'
    )


def _triad_table(t: TriadModel, title: str, s: dict[str, str]) -> str:
    """Bias/scale per axis, the six g, and the nonlinearity terms × axes of one triad.

    Half the text width each, so both triads sit side by side and compare row by row.
    """
    g = [float(x) for x in t.nonorthogonality]
    axes_head = "".join(_th(a, 'width="25%"') for a in AXES)
    rows = [
        f"<tr>{_td(s['bias_short'], 'left')}{''.join(_td(fnum(float(v), '.2f')) for v in t.bias)}</tr>",
        f"<tr>{_td(s['scale_short'], 'left')}{''.join(_td(fnum(float(v), '.2f')) for v in t.scale)}</tr>",
    ]
    if t.layout.n_temp:  # the temperature terms (model.py), about the calibration's reference
        rows += [
            f"<tr>{_td(s['bias_per_c_short'], 'left')}{''.join(_td(fnum(float(v), '+.3f')) for v in t.bias_per_c)}</tr>",
            (
                f"<tr>{_td(s['scale_per_c_short'], 'left')}"
                f"{''.join(_td(fnum(float(v) * 1e6, '+.1f')) for v in t.scale_per_c)}</tr>"
            ),
            (
                f'<tr><td colspan="4" style="font-size: 7px;">'
                f"{esc(s['reference_temp'].format(t=fnum(float(t.reference_c or 0.0), '.2f')))}</td></tr>"
            ),
        ]
    g_rows = "".join(
        f"<tr>{''.join(_th(f'g{i}') for i in range(k, k + 3))}</tr>"
        f"<tr>{''.join(_td(fnum(g[i], '+.4e'), 'center') for i in range(k, k + 3))}</tr>"
        for k in (0, 3)
    )
    coef = t.nl_coefficients
    nl_rows = [
        f"<tr>{_td(_term_html(name), 'left')}{''.join(_td(fnum(float(coef[a, k]), '+.4e')) for a in range(3))}</tr>"
        for k, name in enumerate(t.layout.term_names)
    ]
    if not nl_rows:
        nl_rows.append(f'<tr><td colspan="4" align="center">{s["no_terms"]}</td></tr>')
    sub = 'style="font-size: 8px; margin-top: 4px; margin-bottom: 1px;"'
    form_text = s.get(f"form_{t.layout.form}", esc(t.layout.form))
    return (
        f'<p style="font-size: 9px; font-weight: bold; margin-bottom: 2px;">{title}</p>'
        f"{COEF_TABLE}<tr>{_th(s['axis'], 'align=left')}{axes_head}</tr>{''.join(rows)}</table>"
        f"<p {sub}>{s['nonorth']}</p>{COEF_TABLE}{g_rows}</table>"
        f"<p {sub}>{s['nonlin']} ({form_text}, n = {fnum(t.layout.degree, '.0f')})</p>"
        f"{COEF_TABLE}<tr>{_th(s['term'], 'align=left')}{axes_head}</tr>{''.join(nl_rows)}</table>"
    )


def coefficients(f: Facts, s: dict[str, str]) -> str:
    cal = f.cal
    offset = (
        f'{TABLE}<tr><td width="40%">{s["delta_alpha"]}</td>'
        f'<td align="right" width="12%"><b>{fnum(cal.azimuth_offset_deg, "+.3f", "°")}</b></td>'
        f'<td style="font-size: 7.5px; color: #404040;">{s["delta_alpha_note"]}</td></tr>'
        f'<tr><td>{s["fitted_dip"]}</td><td align="right"><b>{fnum(cal.dip_deg, ".3f", "°")}</b></td>'
        f'<td style="font-size: 7.5px; color: #404040;">({s["site_dip"]}: '
        f"{onum(f.session.site.dip_deg, s, '.2f', '°')})</td></tr></table>"
    )
    return (
        _h(s["sec_coef"])
        + offset
        + f'<p style="font-size: 8px; color: #404040; margin-top: 4px;">{s["coef_intro"]}</p>'
        + '<table width="100%" cellspacing="0" cellpadding="0" style="font-size: 7.5px;"><tr>'
        + f'<td width="49%" valign="top">{_triad_table(cal.accel, s["accelerometers"], s)}</td>'
        + '<td width="2%"></td>'
        + f'<td width="49%" valign="top">{_triad_table(cal.mag, s["magnetometers"], s)}</td>'
        + "</tr></table>"
    )


def fit_quality(f: Facts, s: dict[str, str]) -> str:
    fa, fm = f.cal.fit.accelerometer, f.cal.fit.magnetometer
    unit = esc(fa.units)
    planes = " · ".join(f"{s['plane']} {i}: {fnum(v, '.2e')}" for i, v in enumerate(fa.by_plane))
    noise_a = ", ".join(onum(v, s, ".1f") for v in f.cal.noise.accelerometer_counts)
    noise_m = ", ".join(onum(v, s, ".1f") for v in f.cal.noise.magnetometer_counts)
    suspects = [esc(q) for q in f.cal.fit.suspects]
    rows = [
        (s["acc_rms"], f"{s['all_planes']}: <b>{fnum(fa.rms, '.2e')}</b> {unit} ({planes})"),
        (s["mag_rms_az"], f"<b>{fnum(fm.rms_azimuth_deg, '.3f', '°')}</b>"),
        (s["mag_rms_field"], f"{fnum(fm.rms_total_field, '.2e')} {s['unit_field']}"),
        (s["mag_rms_dip"], fnum(fm.rms_dip_deg, ".3f", "°")),
        (s["noise"], f"{s['accelerometers']}: {noise_a}; {s['magnetometers']}: {noise_m}"),
        (s["suspect"], ", ".join(suspects) if suspects else s["none"]),
    ]
    body = "".join(f'<tr><td width="40%" style="color: #404040;">{k}</td><td>{v}</td></tr>' for k, v in rows)
    return _page_break(_h(s["sec_fit"])) + TABLE + body + "</table>"


def warnings(f: Facts, s: dict[str, str]) -> str:
    items = [esc(w) for w in f.cal.warning_texts(s["lang"]) if w.strip()]  # worded from their codes
    inner = (
        f'<ul style="font-size: 8.5px; -qt-list-indent: 1;">{"".join(f"<li>{w}</li>" for w in items)}</ul>'
        if items
        else f'<p style="font-size: 8.5px;">{s["none"]}</p>'
    )
    return _h(s["sec_warn"]) + inner


def figures(s: dict[str, str], urls: dict[str, str], sizes: dict[str, tuple[float, float]]) -> str:
    """The three figures by resource URL; captions under each, kept with it on one page."""
    out = [_page_break(_h(s["sec_fig"]))]
    for key, cap in (("acc", "fig_acc"), ("mag", "fig_mag"), ("res", "fig_res")):
        w, h = sizes[key]
        out.append(
            f'<p align="center" style="margin-top: 4px;"><img src="{urls[key]}" width="{w:.0f}" height="{h:.0f}"/></p>'
            f'<p style="font-size: 7.5px; color: #303030; margin-bottom: 6px;">{s[cap]}</p>'
        )
    return "".join(out)

"""The certificate's HTML, one function per section, from the decoded calibration.json.

QTextDocument understands a subset of HTML 4 / CSS 2; sizes are given in px because the
document is laid out in points (see certificate.py), so 1px here prints as 1pt.
"""

from __future__ import annotations

import re
from typing import Any

from .values import DASH, date_part, esc, floats, fnum, get, number, utc_text

BORDER = "#8a8a8a"
HEAD_BG = "#eef1f5"
TABLE = (f'<table width="100%" border="1" cellspacing="0" cellpadding="2" '
         f'style="border-collapse: collapse; border-color: {BORDER}; border-style: solid;">')
COEF_TABLE = TABLE.replace("<table ", '<table class="coef" ', 1)
#: applied by certificate.build_document; the coefficient tables are the densest part
STYLESHEET = "table.coef td, table.coef th { font-size: 8px; }"
AXES = ("x", "y", "z")


def _h(text: str) -> str:
    return (f'<p style="font-size: 10.5px; font-weight: bold; color: #1d3557; margin-top: 7px; '
            f'margin-bottom: 3px;">{text}</p>')


def _page_break(block: str) -> str:
    """The same block starting a new page: results on page 2, figures on page 3, so no
    heading is left alone at the foot of a page whatever the table lengths."""
    return block.replace('<p style="', '<p style="page-break-before: always; ', 1)


def _th(text: str, extra: str = "") -> str:
    return f'<th style="background-color: {HEAD_BG}; font-weight: bold;" {extra}>{text}</th>'


def _td(text: str, align: str = "right") -> str:
    return f'<td align="{align}">{text}</td>'


def _term_html(name: Any) -> str:
    """A nonlinearity term name with its powers as superscripts (v^2 → v²)."""
    return re.sub(r"\^(\d+)", r"<sup>\1</sup>", esc(name))


def certificate_id(cal: dict) -> str:
    """Serial plus calibration date, e.g. 0421-20261213: unique per probe per day."""
    serial = get(cal, "probe", "serial")
    day = date_part(get(cal, "created_utc")).replace("-", "")
    return f"{serial if serial not in (None, '') else DASH}-{day if day != DASH else DASH}"


def header(cal: dict, s: dict[str, str], number: str | None = None) -> str:
    """Title and the certificate number; a draft (number None) shows DRAFT in its place."""
    sw = f"{esc(get(cal, 'software', 'name'))} {esc(get(cal, 'software', 'version'))}"
    shown = (f'<span style="color: #b71c1c;">{s["draft_number"]}</span>' if number is None else esc(number))
    return (
        '<table width="100%" cellspacing="0" cellpadding="0" style="border-width: 0;"><tr>'
        f'<td valign="bottom"><p style="font-size: 17px; font-weight: bold; color: #1d3557;">{s["title"]}</p>'
        f'<p style="font-size: 8.5px; color: #404040;">{s["subtitle"]}</p></td>'
        f'<td align="right" valign="bottom"><p style="font-size: 8px; color: #404040;">{s["cert_no"]}</p>'
        f'<p style="font-size: 13px; font-weight: bold;">{shown}</p>'
        f'<p style="font-size: 7.5px; color: #404040;">{s["calibration_id"]} {esc(certificate_id(cal))} · '
        f'{s["issued"]}: {utc_text(get(cal, "created_utc"))} · {sw}</p>'
        '</td></tr></table><hr/>'
    )


def identity(cal: dict, s: dict[str, str]) -> str:
    site = get(cal, "session", "site") or {}
    lat, lon = number(get(site, "latitude_deg")), number(get(site, "longitude_deg"))
    coords = (DASH if lat is None or lon is None else
              f"{abs(lat):.4f}° {s['lat_n'] if lat >= 0 else s['lat_s']}, {abs(lon):.4f}° {s['lon_e'] if lon >= 0 else s['lon_w']}")
    field = (f'{fnum(get(site, "total_field_nt"), ".0f", " " + s["nt"])}; '
             f'{s["dip"]} {fnum(get(site, "dip_deg"), ".2f", "°")}')
    t = get(cal, "temperature") or {}
    temp = (f'{fnum(get(t, "min_c"), ".1f")} … {fnum(get(t, "max_c"), ".1f")} °C '
            f'(Δ {fnum(get(t, "range_c"), ".1f")} °C)')
    pairs = [
        (s["probe_model"], esc(get(cal, "probe", "model"))), (s["serial"], f'<b>{esc(get(cal, "probe", "serial"))}</b>'),
        (s["cal_date"], date_part(get(cal, "created_utc"))), (s["session_started"], utc_text(get(cal, "session", "started_utc"))),
        (s["operator"], esc(get(cal, "session", "operator"))), (s["site"], esc(get(site, "name"))),
        (s["coordinates"], coords), (s["field"], field),
        (s["positions"], fnum(get(cal, "session", "positions"), ".0f")), (s["temperature"], temp),
    ]
    rows = []
    for i in range(0, len(pairs), 2):
        cells = "".join(f'<td width="21%" style="color: #404040;">{k}</td><td width="29%">{v}</td>' for k, v in pairs[i:i + 2])
        rows.append(f"<tr>{cells}</tr>")
    return _h(s["sec_identity"]) + TABLE + "".join(rows) + "</table>"


def status(cal: dict, s: dict[str, str], approval: str = "") -> str:
    """The quality-gate result; `approval` (desk_sections.approval) is printed in the same box."""
    ok = get(cal, "accepted") is True
    color, bg = ("#1b5e20", "#e8f5e9") if ok else ("#b71c1c", "#fdecea")
    word = s["accepted"] if ok else s["not_accepted"]
    note = s["accepted_note"] if ok else s["not_accepted_note"]
    body = [(f'<p style="font-size: 8.5px;"><span style="font-size: 13px; font-weight: bold; color: {color};">'
             f'{s["status"]}: {word}</span>&nbsp;&nbsp; {note}</p>')]
    failures = [f for f in (get(cal, "gate_failures") or []) if isinstance(f, dict)]
    if failures:
        items = []
        for f in failures:
            pos = [esc(p) for p in (f.get("positions") or [])]
            where = f' ({s["at_positions"]}: <b>{", ".join(pos)}</b>)' if pos else ""
            items.append(f'<li><b>{esc(f.get("gate"))}</b>: {esc(f.get("message"))}{where}</li>')
        body.append(f'<p style="font-size: 8.5px; font-weight: bold; margin-top: 3px; margin-bottom: 0px;">{s["failed_gates"]}:</p>'
                    f'<ul style="font-size: 8.5px; margin-top: 1px; margin-bottom: 0px; -qt-list-indent: 1;">{"".join(items)}</ul>')
    return (f'<table width="100%" cellspacing="0" cellpadding="5" border="1" style="margin-top: 8px; '
            f'border-collapse: collapse; border-color: {color}; border-style: solid;">'
            f'<tr><td style="background-color: {bg};">{"".join(body)}{approval}</td></tr></table>')


def _model_row(title: str, m: Any, s: dict[str, str]) -> str:
    form = get(m, "form")
    form_text = DASH if form is None else s.get(f"form_{form}", esc(form))
    terms = get(m, "terms")
    n_terms = str(len(terms)) if isinstance(terms, list) else DASH
    return (f'<tr>{_td(title, "left")}{_td(f"{form_text} (<i>{esc(form)}</i>)", "left")}'
            f'{_td(fnum(get(m, "degree"), ".0f"), "center")}{_td(n_terms, "center")}'
            f'{_td(fnum(get(m, "ridge"), "g"), "center")}</tr>')


def method(cal: dict, s: dict[str, str]) -> str:
    m = get(cal, "method") or {}
    name = get(m, "name")
    coupled = get(m, "coupled_refinement")
    coupled_text = DASH if coupled is None else (s["yes"] if coupled else s["no"])
    lead = (f'<p style="margin-top: 0px; margin-bottom: 3px;">{s["method_name"]}: {s["method_hybrid"] if name == "hybrid" else esc(name)}. '
            f'{s["solver"]}: {esc(get(m, "solver"))}. {s["coupled"]}: {coupled_text}.</p>')
    head = (f'<tr>{_th(s["triad"], "align=left width=17%")}{_th(s["nl_model"], "align=left")}'
            f'{_th(s["degree"], "width=11%")}{_th(s["n_terms"], "width=13%")}{_th(s["ridge"], "width=17%")}</tr>')
    return (_h(s["sec_method"]) + lead + TABLE + head + _model_row(s["accelerometers"], get(m, "accelerometer"), s)
            + _model_row(s["magnetometers"], get(m, "magnetometer"), s) + "</table>")


def _triad_table(t: Any, title: str, s: dict[str, str]) -> str:
    """Bias/scale per axis, the six g, and the nonlinearity terms × axes of one triad.

    Half the text width each, so both triads sit side by side and compare row by row.
    """
    bias, scale = floats(get(t, "bias"), 3), floats(get(t, "scale"), 3)
    g = floats(get(t, "nonorthogonality"), 6)
    axes_head = "".join(_th(a, 'width="25%"') for a in AXES)
    rows = [f'<tr>{_td(s["bias_short"], "left")}{"".join(_td(fnum(v, ".2f")) for v in bias)}</tr>',
            f'<tr>{_td(s["scale_short"], "left")}{"".join(_td(fnum(v, ".2f")) for v in scale)}</tr>']
    g_rows = "".join(
        f'<tr>{"".join(_th(f"g{i}") for i in range(k, k + 3))}</tr>'
        f'<tr>{"".join(_td(fnum(g[i], "+.4e"), "center") for i in range(k, k + 3))}</tr>' for k in (0, 3))
    nl = get(t, "nonlinearity") or {}
    terms = get(nl, "terms") if isinstance(get(nl, "terms"), list) else []
    coef = get(nl, "coefficients") if isinstance(get(nl, "coefficients"), list) else []
    nl_rows = []
    for k, name in enumerate(terms):
        vals = [get(coef, a, k) for a in range(3)]
        nl_rows.append(f'<tr>{_td(_term_html(name), "left")}{"".join(_td(fnum(v, "+.4e")) for v in vals)}</tr>')
    if not nl_rows:
        nl_rows.append(f'<tr><td colspan="4" align="center">{s["no_terms"]}</td></tr>')
    sub = 'style="font-size: 8px; margin-top: 4px; margin-bottom: 1px;"'
    form_text = s.get(f"form_{get(nl, 'form')}", esc(get(nl, "form")))
    return (
        f'<p style="font-size: 9px; font-weight: bold; margin-bottom: 2px;">{title}</p>'
        f'{COEF_TABLE}<tr>{_th(s["axis"], "align=left")}{axes_head}</tr>{"".join(rows)}</table>'
        f'<p {sub}>{s["nonorth"]}</p>{COEF_TABLE}{g_rows}</table>'
        f'<p {sub}>{s["nonlin"]} ({form_text}, n = {fnum(get(nl, "degree"), ".0f")})</p>'
        f'{COEF_TABLE}<tr>{_th(s["term"], "align=left")}{axes_head}</tr>{"".join(nl_rows)}</table>'
    )


def coefficients(cal: dict, s: dict[str, str]) -> str:
    site_dip = get(cal, "session", "site", "dip_deg")
    offset = (
        f'{TABLE}<tr><td width="40%">{s["delta_alpha"]}</td>'
        f'<td align="right" width="12%"><b>{fnum(get(cal, "azimuth_offset_deg"), "+.3f", "°")}</b></td>'
        f'<td style="font-size: 7.5px; color: #404040;">{s["delta_alpha_note"]}</td></tr>'
        f'<tr><td>{s["fitted_dip"]}</td><td align="right"><b>{fnum(get(cal, "dip_deg"), ".3f", "°")}</b></td>'
        f'<td style="font-size: 7.5px; color: #404040;">({s["site_dip"]}: {fnum(site_dip, ".2f", "°")})</td></tr></table>'
    )
    return (_h(s["sec_coef"]) + offset + f'<p style="font-size: 8px; color: #404040; margin-top: 4px;">{s["coef_intro"]}</p>'
            + '<table width="100%" cellspacing="0" cellpadding="0" style="font-size: 7.5px;"><tr>'
            + f'<td width="49%" valign="top">{_triad_table(get(cal, "accelerometer"), s["accelerometers"], s)}</td>'
            + '<td width="2%"></td>'
            + f'<td width="49%" valign="top">{_triad_table(get(cal, "magnetometer"), s["magnetometers"], s)}</td>'
            + '</tr></table>')


def fit_quality(cal: dict, s: dict[str, str]) -> str:
    fa, fm = get(cal, "fit", "accelerometer") or {}, get(cal, "fit", "magnetometer") or {}
    unit = esc(get(fa, "units") or s["unit_g"])
    planes = " · ".join(f'{s["plane"]} {i}: {fnum(get(fa, "by_plane", str(i)), ".2e")}' for i in range(3))
    noise_a = ", ".join(fnum(v, ".1f") for v in floats(get(cal, "noise", "accelerometer_counts"), 3))
    noise_m = ", ".join(fnum(v, ".1f") for v in floats(get(cal, "noise", "magnetometer_counts"), 3))
    suspects = [esc(q.get("id")) for q in (get(cal, "fit", "positions") or []) if isinstance(q, dict) and q.get("suspect")]
    rows = [
        (s["acc_rms"], f'{s["all_planes"]}: <b>{fnum(get(fa, "rms"), ".2e")}</b> {unit} ({planes})'),
        (s["mag_rms_az"], f'<b>{fnum(get(fm, "rms_azimuth_deg"), ".3f", "°")}</b>'),
        (s["mag_rms_field"], f'{fnum(get(fm, "rms_total_field"), ".2e")} {s["unit_field"]}'),
        (s["mag_rms_dip"], fnum(get(fm, "rms_dip_deg"), ".3f", "°")),
        (s["noise"], f'{s["accelerometers"]}: {noise_a}; {s["magnetometers"]}: {noise_m}'),
        (s["suspect"], ", ".join(suspects) if suspects else s["none"]),
    ]
    body = "".join(f'<tr><td width="40%" style="color: #404040;">{k}</td><td>{v}</td></tr>' for k, v in rows)
    return _page_break(_h(s["sec_fit"])) + TABLE + body + "</table>"


def uncertainty(cal: dict, s: dict[str, str]) -> str:
    u = get(cal, "uncertainty") or {}
    head = f'<tr>{_th(s["quantity"], "align=left")}{_th(s["rms"])}{_th(s["max"])}</tr>'
    expanded = get(u, "coverage_factor") is not None
    rms_key, max_key = ("U_rms", "U_max") if expanded else ("rms", "max")
    rows = "".join(
        f'<tr>{_td(s[q], "left")}{_td(fnum(get(u, key, rms_key), ".3f", "°"))}{_td(fnum(get(u, key, max_key), ".3f", "°"))}</tr>'
        for q, key in (("zenith", "zenith_deg"), ("azimuth", "azimuth_deg"), ("toolface", "toolface_deg")))
    for label, key in (("unc_delta_alpha", "azimuth_offset_deg"), ("unc_dip", "dip_deg")):
        if key in u or key == "azimuth_offset_deg":
            rows += f'<tr>{_td(s[label], "left")}{_td(fnum(get(u, key), ".3f", "°"))}{_td(DASH)}</tr>'
    cov = get(u, "coverage")
    cov_text = s["expanded_k2"] if expanded else (s["sigma"] if cov in (None, "1 sigma") else esc(cov))
    return (_h(s["sec_unc"]) + TABLE + head + rows + "</table>"
            + f'<p style="font-size: 7.5px; color: #404040;">{s["coverage"]}: {cov_text}</p>')


def verification(cal: dict, s: dict[str, str]) -> str:
    rows = [v for v in (get(cal, "verification") or []) if isinstance(v, dict)]
    if not rows:
        return _h(s["sec_ver"]) + f'<p style="font-size: 8.5px;">{s["ver_none"]}</p>'
    z, a, t = s["zenith"], s["azimuth"], s["toolface_short"]
    head = (f'<thead><tr>{_th(s["ver_id"], "rowspan=2 align=left")}{_th(s["reference"], "colspan=2")}'
            f'{_th(s["computed"], "colspan=3")}{_th(s["error"], "colspan=2")}</tr>'
            f'<tr>{_th(z)}{_th(a)}{_th(z)}{_th(a)}{_th(t)}{_th(z)}{_th(a)}</tr></thead>')
    body, ez, ea = [], [], []
    for v in rows:
        e_z, e_a = number(get(v, "error", "zenith_deg")), number(get(v, "error", "azimuth_deg"))
        ez += [abs(e_z)] if e_z is not None else []
        ea += [abs(e_a)] if e_a is not None else []
        cells = [fnum(get(v, "reference", "zenith_deg"), ".2f", "°"), fnum(get(v, "reference", "azimuth_deg"), ".2f", "°"),
                 fnum(get(v, "computed", "zenith_deg"), ".2f", "°"), fnum(get(v, "computed", "azimuth_deg"), ".2f", "°"),
                 fnum(get(v, "computed", "toolface_deg"), ".2f", "°"), fnum(e_z, "+.3f", "°"), fnum(e_a, "+.3f", "°")]
        body.append(f'<tr>{_td(esc(v.get("id")), "left")}{"".join(_td(c) for c in cells)}</tr>')
    mx = (f'<p style="font-size: 8.5px; margin-top: 3px;"><b>{s["max_abs"]}:</b> {z} '
          f'<b>{fnum(max(ez) if ez else None, ".3f", "°")}</b>, {a} <b>{fnum(max(ea) if ea else None, ".3f", "°")}</b></p>')
    note = f'<p style="font-size: 7.5px; color: #404040;">{s["ver_note"]}</p>'
    return _h(s["sec_ver"]) + TABLE + head + "".join(body) + "</table>" + mx + note


def warnings(cal: dict, s: dict[str, str]) -> str:
    items = [esc(w) for w in (get(cal, "warnings") or []) if isinstance(w, str) and w.strip()]
    inner = (f'<ul style="font-size: 8.5px; -qt-list-indent: 1;">{"".join(f"<li>{w}</li>" for w in items)}</ul>' if items
             else f'<p style="font-size: 8.5px;">{s["none"]}</p>')
    return _h(s["sec_warn"]) + inner


def figures(s: dict[str, str], urls: dict[str, str], sizes: dict[str, tuple[float, float]]) -> str:
    """The three figures by resource URL; captions under each, kept with it on one page."""
    out = [_page_break(_h(s["sec_fig"]))]
    for key, cap in (("acc", "fig_acc"), ("mag", "fig_mag"), ("res", "fig_res")):
        w, h = sizes[key]
        out.append(f'<p align="center" style="margin-top: 4px;"><img src="{urls[key]}" width="{w:.0f}" height="{h:.0f}"/></p>'
                   f'<p style="font-size: 7.5px; color: #303030; margin-bottom: 6px;">{s[cap]}</p>')
    return "".join(out)


def closing(cal: dict, s: dict[str, str]) -> str:
    sha = get(cal, "session_sha256")
    sha_text = esc(sha) if isinstance(sha, str) else DASH
    line = "_" * 26
    operator = esc(get(cal, "session", "operator"))
    sig = (f'<table width="100%" cellspacing="0" cellpadding="3" style="margin-top: 10px;">'
           f'<tr><td width="25%">{s["calibrated_by"]}</td><td width="28%">{line}<br/><span style="font-size: 7px;">'
           f'{s["signature"]}</span></td><td width="27%">{operator}<br/><span style="font-size: 7px;">{s["name"]}</span></td>'
           f'<td>{"_" * 14}<br/><span style="font-size: 7px;">{s["date"]}</span></td></tr>'
           f'<tr><td style="padding-top: 14px;">{s["checked_by"]}</td><td>{line}<br/><span style="font-size: 7px;">'
           f'{s["signature"]}</span></td><td>{"_" * 22}<br/><span style="font-size: 7px;">{s["name"]}</span></td>'
           f'<td>{"_" * 14}<br/><span style="font-size: 7px;">{s["date"]}</span></td></tr></table>')
    return (f'<p style="font-size: 8px; margin-top: 10px;">{s["session_file"]}: {esc(get(cal, "session", "file"))}<br/>{s["sha"]}:<br/>'
            f'<span style="font-family: \'DejaVu Sans Mono\'; font-size: 7.5px;">{sha_text}</span></p>' + sig)

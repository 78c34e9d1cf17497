"""The certificate's ISO/IEC 17025:2017 §7.8.2 / §7.8.4 content: laboratory, customer, item,
method and deviations, results with U (k = 2), conditions, traceability, decision rule,
statements, signatures, and the annex's uncertainty budget and residual table.

HTML like sections.py; the data are the decoded calibration.json, the lab settings and the
verification tolerance of the probe model. Every label comes from strings.py.
"""

from __future__ import annotations

from typing import Any

from .sections import TABLE, _h, _page_break, _td, _th
from .values import DASH, date_part, esc, fnum, get, number, utc_text

KEY_COLOR = "#404040"
PASS_COLOR = "#1b5e20"
FAIL_COLOR = "#b71c1c"


def _pairs(pairs: list[tuple[str, str]], cols: int = 2) -> str:
    rows = []
    w_k, w_v = (21, 29) if cols == 2 else (30, 70)
    for i in range(0, len(pairs), cols):
        cells = "".join(f'<td width="{w_k}%" style="color: {KEY_COLOR};">{k}</td><td width="{w_v}%">{v}</td>'
                        for k, v in pairs[i:i + cols])
        rows.append(f"<tr>{cells}</tr>")
    return TABLE + "".join(rows) + "</table>"


def _p(text: str, size: float = 8.5, extra: str = "") -> str:
    return f'<p style="font-size: {size}px; margin-top: 2px; margin-bottom: 2px; {extra}">{text}</p>'


def laboratory(lab: dict[str, Any], s: dict[str, str]) -> str:
    """§7.8.2.1 b: the laboratory's name and address, and where the work was done."""
    where = lab.get("location") or lab.get("address")
    name = f'<b>{esc(lab.get("name"))}</b>' if lab.get("name") else s["lab_not_set"]
    pairs = [(s["lab_name"], name), (s["lab_address"], esc(lab.get("address"))),
             (s["lab_location"], esc(where)), (s["lab_accreditation"], esc(lab.get("accreditation")))]
    return _h(s["sec_lab"]) + _pairs(pairs)


def item(cal: dict, s: dict[str, str]) -> str:
    """§7.8.2.1 e–h, §7.8.4.1: customer, the item (model, serial, board/firmware), the dates."""
    probe = get(cal, "probe") or {}
    hw = [f'{s["board"]} {esc(probe.get("board"))}' if probe.get("board") else "",
          f'{s["firmware"]} {esc(probe.get("firmware"))}' if probe.get("firmware") else ""]
    hw_text = ", ".join(h for h in hw if h) or s["not_reported"]
    customer = get(cal, "session", "customer")
    pairs = [
        (s["customer"], esc(customer) if isinstance(customer, str) and customer.strip() else DASH),
        (s["probe_model"], esc(probe.get("model"))),
        (s["serial"], f'<b>{esc(probe.get("serial"))}</b>'), (s["board_firmware"], hw_text),
        (s["cal_date"], date_part(get(cal, "session", "started_utc"))), (s["issue_date"], date_part(get(cal, "created_utc"))),
        (s["session_started"], utc_text(get(cal, "session", "started_utc"))),
        (s["positions"], fnum(get(cal, "session", "positions"), ".0f")),
    ]
    return _h(s["sec_item"]) + _pairs(pairs)


def deviations(cal: dict) -> list[tuple[str, dict[str, Any]]]:
    """What departs from the method as planned: (code, params), formatted by each language."""
    out: list[tuple[str, dict[str, Any]]] = []
    excluded = get(cal, "fit", "excluded") or []
    if excluded:
        out.append(("dev_excluded", {"ids": ", ".join(str(x) for x in excluded)}))
    planned = 48
    calib = [p for p in (get(cal, "fit", "positions") or []) if isinstance(p, dict)]
    if calib and len(calib) < planned:
        out.append(("dev_missing", {"n": len(calib), "planned": planned}))
    if not (get(cal, "verification") or []):
        out.append(("dev_no_verification", {}))
    return out


def method(cal: dict, s: dict[str, str]) -> str:
    """§7.8.2.1 c: the method, the models it chose, the software, and any deviation."""
    m = get(cal, "method") or {}
    name = get(m, "name")
    described = s["method_hybrid"] if name == "hybrid" else s["method_gradient"] if name == "paper-gradient" else esc(name)

    def model(t: Any) -> str:
        form = get(t, "form")
        text = DASH if form is None else s.get(f"form_{form}", esc(form))
        return f'{text}, {s["degree"]} {fnum(get(t, "degree"), ".0f")}, {s["ridge"]} {fnum(get(t, "ridge"), "g")}'

    coupled = get(m, "coupled_refinement")
    devs = deviations(cal)
    dev_text = "; ".join(s[c].format(**p) for c, p in devs) if devs else s["dev_none"]
    pairs = [
        (s["method_name"], described),
        (s["solver"], s["solver_hybrid"] if name == "hybrid" else s["solver_gradient"]),
        (s["accelerometers"], model(get(m, "accelerometer"))), (s["magnetometers"], model(get(m, "magnetometer"))),
        (s["coupled"], DASH if coupled is None else (s["yes"] if coupled else s["no"])),
        (s["software"], f'{esc(get(cal, "software", "name"))} {esc(get(cal, "software", "version"))}'),
        (s["deviations"], dev_text),
    ]
    return _h(s["sec_method"]) + _pairs(pairs, cols=1)


def conformity(err: float | None, u: float | None, tol: float | None) -> str | None:
    """The guarded-acceptance verdict (ILAC-G8:09/2019, guard band w = U): 'pass' when
    |error| + U ≤ tolerance, 'fail' otherwise; None when there is nothing to decide."""
    if err is None or tol is None:
        return None
    return "pass" if abs(err) + (u or 0.0) <= tol else "fail"


def verification(cal: dict, tol: dict[str, float], s: dict[str, str]) -> str:
    """§7.8.2.1 l, §7.8.4.1 a: reference, measured, error and U (k = 2) per verification position."""
    rows = [v for v in (get(cal, "verification") or []) if isinstance(v, dict)]
    if not rows:
        return _h(s["sec_results"]) + _p(s["ver_none"])
    z, a, t = s["zenith"], s["azimuth"], s["toolface_short"]
    head = (f'<thead><tr>{_th(s["pos_short"], "rowspan=2 align=left")}{_th(z, "colspan=4")}{_th(a, "colspan=4")}'
            f'{_th(t, "colspan=2")}{_th(s["conformity"], "rowspan=2")}</tr><tr>'
            + "".join(_th(x) for x in (s["ref_short"], s["meas_short"], s["error"], s["u_k2"]) * 2)
            + _th(s["meas_short"]) + _th(s["u_k2"]) + '</tr></thead>')
    body, ez, ea = [], [], []
    verdicts = []
    for v in rows:
        e_z, e_a = number(get(v, "error", "zenith_deg")), number(get(v, "error", "azimuth_deg"))
        u_ez, u_ea = number(get(v, "error_uncertainty", "zenith_deg")), number(get(v, "error_uncertainty", "azimuth_deg"))
        ez += [abs(e_z)] if e_z is not None else []
        ea += [abs(e_a)] if e_a is not None else []
        vz = conformity(e_z, u_ez, tol.get("zenith_deg"))
        va = conformity(e_a, u_ea, tol.get("azimuth_deg"))
        verdict = None if vz is None and va is None else ("fail" if "fail" in (vz, va) else "pass")
        verdicts.append(verdict)
        cells = [fnum(get(v, "reference", "zenith_deg"), ".2f", "°"), fnum(get(v, "computed", "zenith_deg"), ".2f", "°"),
                 fnum(e_z, "+.3f", "°"), fnum(u_ez, ".3f", "°"),
                 fnum(get(v, "reference", "azimuth_deg"), ".2f", "°"), fnum(get(v, "computed", "azimuth_deg"), ".2f", "°"),
                 fnum(e_a, "+.3f", "°"), fnum(u_ea, ".3f", "°"),
                 fnum(get(v, "computed", "toolface_deg"), ".2f", "°"), fnum(get(v, "uncertainty", "toolface_deg"), ".3f", "°")]
        color = PASS_COLOR if verdict == "pass" else FAIL_COLOR
        mark = DASH if verdict is None else f'<span style="color: {color}; font-weight: bold;">{s["v_" + verdict]}</span>'
        body.append(f'<tr>{_td(esc(v.get("id")), "left")}{"".join(_td(c) for c in cells)}{_td(mark, "center")}</tr>')
    mx = _p(f'<b>{s["max_abs"]}:</b> {z} <b>{fnum(max(ez) if ez else None, ".3f", "°")}</b>, '
            f'{a} <b>{fnum(max(ea) if ea else None, ".3f", "°")}</b>')
    note = _p(s["ver_note_u"], 7.5, f"color: {KEY_COLOR};")
    return (_h(s["sec_results"]) + '<table class="coef"' + TABLE[6:] + head + "".join(body) + "</table>" + mx + note
            + decision_rule(tol, verdicts, s))


def decision_rule(tol: dict[str, float], verdicts: list[str | None], s: dict[str, str]) -> str:
    """§7.8.6: the rule behind pass/fail, stated, and the statement of conformity."""
    rule = s["rule_text"].format(tz=fnum(tol.get("zenith_deg"), "g", "°"), ta=fnum(tol.get("azimuth_deg"), "g", "°"),
                                 model=esc(tol.get("model")), source=esc(tol.get("source")))
    decided = [v for v in verdicts if v is not None]
    if not decided:
        verdict = s["conf_none"]
    elif all(v == "pass" for v in decided):
        verdict = f'<b style="color: {PASS_COLOR};">{s["conf_pass"]}</b>'
    else:
        verdict = f'<b style="color: {FAIL_COLOR};">{s["conf_fail"]}</b>'
    return (f'<p style="font-size: 9px; font-weight: bold; margin-top: 5px; margin-bottom: 1px;">{s["sec_rule"]}</p>'
            + _p(rule) + _p(verdict))


def uncertainty_statement(cal: dict, s: dict[str, str]) -> str:
    """§7.8.4.1 a, 7.8.3.1 c: U with its coverage factor, and how it depends on the attitude."""
    u = get(cal, "uncertainty") or {}
    by = [r for r in (get(u, "by_zenith") or []) if isinstance(r, dict)]
    if not by:
        return _h(s["sec_unc"]) + _p(s["unc_none"])
    head = (f'<tr>{_th(s["zenith_set"], "align=left")}'
            + "".join(_th(f'{fnum(r.get("zenith_deg"), ".0f", "°")}') for r in by) + '</tr>')
    rows = "".join(
        f'<tr>{_td(f"U, {s[q]}", "left")}' + "".join(_td(fnum(r.get(f"U_{q}_deg"), ".3f", "°")) for r in by) + "</tr>"
        for q in ("zenith", "azimuth", "toolface"))
    extra = (f'{s["unc_delta_alpha"]} (u): {fnum(get(u, "azimuth_offset_deg"), ".3f", "°")}; '
             f'{s["unc_dip"]} (u): {fnum(get(u, "dip_deg"), ".3f", "°")}')
    return (_h(s["sec_unc"]) + _p(s["unc_statement"].format(k=fnum(get(u, "coverage_factor"), "g")))
            + TABLE + head + rows + "</table>" + _p(s["unc_by_zenith_note"], 7.5, f"color: {KEY_COLOR};")
            + _p(extra, 8))


def conditions(cal: dict, s: dict[str, str]) -> str:
    """§7.8.4.1 a: the conditions that influence the results."""
    site = get(cal, "session", "site") or {}
    t = get(cal, "temperature") or {}
    temp = (f'{fnum(get(t, "min_c"), ".1f")} … {fnum(get(t, "max_c"), ".1f")} °C '
            f'(Δ {fnum(get(t, "range_c"), ".1f")} °C)')
    src = site.get("field_source")
    source = esc(src) if isinstance(src, str) and src.strip() else s["field_source_site"]
    lat, lon = number(get(site, "latitude_deg")), number(get(site, "longitude_deg"))
    coords = (DASH if lat is None or lon is None else
              f"{abs(lat):.4f}° {s['lat_n'] if lat >= 0 else s['lat_s']}, "
              f"{abs(lon):.4f}° {s['lon_e'] if lon >= 0 else s['lon_w']}")
    pairs = [
        (s["temperature"], temp), (s["site"], esc(site.get("stand") or site.get("name"))),
        (s["total_field"], fnum(get(site, "total_field_nt"), ".0f", " " + s["nt"])),
        (s["dip_site"], fnum(get(site, "dip_deg"), ".2f", "°")),
        (s["field_source"], source), (s["coordinates"], coords),
        (s["delta_alpha"], fnum(get(cal, "azimuth_offset_deg"), "+.3f", "°")),
        (s["fitted_dip"], fnum(get(cal, "dip_deg"), ".3f", "°")),
    ]
    return _h(s["sec_conditions"]) + _pairs(pairs)


def traceability(cal: dict, s: dict[str, str]) -> str:
    """§7.8.4.1, 6.5: the stand's and the quadrant's own certificates (from the stand profile)."""
    prof = get(cal, "uncertainty", "stand_profile") or {}

    def cert(key: str) -> str:
        v = prof.get(key)
        return esc(v) if isinstance(v, str) and v.strip() else s["cert_not_given"]

    # the shipped default's name is in English; a lab's own profile names itself
    lab_copy = len(prof.get("sources") or []) > 1
    pairs = [(s["stand_profile"], esc(prof.get("name")) if lab_copy else s["profile_default"]),
             (s["stand_cert"], cert("stand_certificate")),
             (s["quadrant_cert"], cert("quadrant_certificate")), (s["field_reference"], s["field_reference_text"])]
    return _h(s["sec_trace"]) + _pairs(pairs, cols=1)


def statements(cal: dict, lab: dict[str, Any], s: dict[str, str], due: str | None) -> str:
    """§7.8.2.1 o (results relate only to the item), §7.8.2.2, §7.8.4.3 (no due date unless asked)."""
    out = _p(f'<b>{s["only_item"]}</b>') + _p(s["no_partial"])
    if due:
        out += _p(s["recal_due"].format(date=due))
    return out


def signatures(cal: dict, lab: dict[str, Any], s: dict[str, str]) -> str:
    """§7.8.2.1 p: who calibrated, who authorises the certificate."""
    line = "_" * 24
    who = esc(lab.get("authorised_by"))
    title = esc(lab.get("authorised_title")) if lab.get("authorised_title") else ""
    return (f'<table width="100%" cellspacing="0" cellpadding="3" style="margin-top: 8px;">'
            f'<tr><td width="24%">{s["calibrated_by"]}</td><td width="30%">{esc(get(cal, "session", "operator"))}'
            f'<br/><span style="font-size: 7px;">{s["name"]}</span></td>'
            f'<td width="26%">{line}<br/><span style="font-size: 7px;">{s["signature"]}</span></td>'
            f'<td>{"_" * 12}<br/><span style="font-size: 7px;">{s["date"]}</span></td></tr>'
            f'<tr><td style="padding-top: 12px;">{s["authorised_by"]}</td><td>{who}{"<br/>" + title if title else ""}'
            f'<br/><span style="font-size: 7px;">{s["name"]}</span></td>'
            f'<td>{line}<br/><span style="font-size: 7px;">{s["signature"]}</span></td>'
            f'<td>{"_" * 12}<br/><span style="font-size: 7px;">{s["date"]}</span></td></tr></table>')


def annex_title(s: dict[str, str]) -> str:
    return _page_break(_h(s["sec_annex"])) + _p(s["annex_note"], 8, f"color: {KEY_COLOR};")


def budget(cal: dict, s: dict[str, str]) -> str:
    """The uncertainty budget: each component, its value, its law, how it entered, its share."""
    u = get(cal, "uncertainty") or {}
    comps = [c for c in (get(u, "components") or []) if isinstance(c, dict)]
    if not comps:
        return _h(s["sec_budget"]) + _p(s["unc_none"])
    head = (f'<tr>{_th(s["b_component"], "align=left")}{_th(s["b_type"])}{_th(s["b_value"])}'
            f'{_th(s["b_law"])}{_th(s["b_u"])}{_th(s["b_entered"], "align=left")}'
            f'{_th(s["b_share_z"])}{_th(s["b_share_a"])}{_th(s["b_share_t"])}</tr>')
    rows = []
    for c in comps:
        key, unit = str(c.get("key")), c.get("unit")
        value_spec = ".1e" if key.endswith("per_c") else ".4f"
        unit_text = s["per_c"] if key.endswith("per_c") else ("°" if unit == "°" else "")
        share = c.get("contribution_deg") or {}
        rows.append(
            f'<tr>{_td(s.get("c_" + key, esc(key)), "left")}{_td(esc(c.get("type")), "center")}'
            f'{_td(fnum(c.get("value"), value_spec, unit_text))}'
            f'{_td(s.get("law_" + str(c.get("distribution")), esc(c.get("distribution"))), "center")}'
            f'{_td(fnum(c.get("standard_uncertainty"), value_spec if key != "reading_noise" else ".1e", unit_text))}'
            f'{_td(s.get("how_" + str(c.get("entered")), esc(c.get("entered"))), "left")}'
            + "".join(_td(fnum(share.get(q), ".4f", "°")) for q in ("zenith", "azimuth", "toolface")) + "</tr>")
    note = _p(s["budget_note"].format(k=fnum(get(u, "coverage_factor"), "g")), 7.5, f"color: {KEY_COLOR};")
    return _h(s["sec_budget"]) + '<table class="coef"' + TABLE[6:] + head + "".join(rows) + "</table>" + note


def residual_table(cal: dict, s: dict[str, str]) -> str:
    """Residuals per position, in plan order, in two columns of rows."""
    rows = [p for p in (get(cal, "fit", "positions") or []) if isinstance(p, dict)]
    if not rows:
        return ""
    head = (f'{_th(s["ver_id"], "align=left")}{_th(s["r_acc"])}{_th(s["r_az"])}{_th(s["r_field"])}'
            f'{_th(s["r_dip"])}')

    def cells(p: dict) -> str:
        mark = f' <span style="color: {FAIL_COLOR};">*</span>' if p.get("suspect") else ""
        return (f'{_td(esc(p.get("id")) + mark, "left")}{_td(fnum(p.get("accelerometer_residual"), "+.1e"))}'
                f'{_td(fnum(p.get("azimuth_residual_deg"), "+.3f", "°"))}{_td(fnum(p.get("total_field_residual"), "+.1e"))}'
                f'{_td(fnum(p.get("dip_residual_deg"), "+.3f", "°"))}')

    half = (len(rows) + 1) // 2
    body = "".join(f'<tr>{cells(rows[i])}<td width="2%"></td>{cells(rows[i + half]) if i + half < len(rows) else ""}</tr>'
                   for i in range(half))
    return (_h(s["sec_residuals"]) + '<table class="coef"' + TABLE[6:] + f'<tr>{head}<th></th>{head}</tr>' + body
            + "</table>" + _p(s["residuals_note"], 7.5, f"color: {KEY_COLOR};"))


def data_files(cal: dict, s: dict[str, str], attached: list[str]) -> str:
    """The session's SHA-256 and the files attached to this PDF."""
    sha = get(cal, "session_sha256")
    sha_text = esc(sha) if isinstance(sha, str) and sha else DASH
    files = ", ".join(esc(a) for a in attached) if attached else DASH
    mono = f'<span style="font-family: \'DejaVu Sans Mono\'; font-size: 7.5px;">{sha_text}</span>'
    return (_h(s["sec_data"]) + _pairs([(s["session_file"], esc(get(cal, "session", "file"))),
                                        (s["sha"], mono), (s["attached"], files)], cols=1))


def end(s: dict[str, str]) -> str:
    """A clear end (§7.8.2.1 d)."""
    return (f'<p align="center" style="font-size: 9px; font-weight: bold; margin-top: 10px;">'
            f'— {s["end_of_certificate"]} —</p>')

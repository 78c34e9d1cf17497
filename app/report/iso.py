"""The certificate's ISO/IEC 17025:2017 §7.8.2 / §7.8.4 content: laboratory, customer, item,
method and deviations, results with U (k = 2), conditions, traceability, decision rule,
statements, signatures, and the annex's uncertainty budget and residual table.

HTML like sections.py; the data are the typed calibration with the lab settings and the
verification tolerance of the probe model (facts.py). Every label comes from strings.py.
"""

from __future__ import annotations

from collections.abc import Sequence

from app.core.results import FitPosition, ProbeModelTolerance, TriadMethod, max_abs
from app.core.temperature_u import AtTemperature, ZenithRow

from .facts import Facts, ZenithU
from .issue import DRAFT, Issue
from .sections import TABLE, _h, _page_break, _td, _th
from .values import date_part, esc, fnum, onum, otext, utc_text

KEY_COLOR = "#404040"
#: twelve columns of whole words ("359.99°", "Погрешность") fit the page with 1 pt padding
VERIFICATION_TABLE = '<table class="coef"' + TABLE[6:].replace('cellpadding="2"', 'cellpadding="1"', 1)
PASS_COLOR = "#1b5e20"
#: the three angles and their labels in the U tables (the toolface by its short name)
ANGLE_LABELS = (("zenith", "zenith"), ("azimuth", "azimuth"), ("toolface", "toolface_short"))
FAIL_COLOR = "#b71c1c"


def _pairs(pairs: list[tuple[str, str]], cols: int = 2) -> str:
    rows = []
    w_k, w_v = (21, 29) if cols == 2 else (30, 70)
    for i in range(0, len(pairs), cols):
        cells = "".join(
            f'<td width="{w_k}%" style="color: {KEY_COLOR};">{k}</td><td width="{w_v}%">{v}</td>'
            for k, v in pairs[i : i + cols]
        )
        rows.append(f"<tr>{cells}</tr>")
    return TABLE + "".join(rows) + "</table>"


def issued_text(issue: Issue, s: dict[str, str]) -> str:
    """The date of issue: the approval's (the registry's time), or, for a draft, that it is
    not issued yet — never the date of the solve, which issues nothing."""
    if issue.draft or issue.approved_utc is None:
        return s["not_issued"]
    return date_part(issue.approved_utc)


def _p(text: str, size: float = 8.5, extra: str = "") -> str:
    return f'<p style="font-size: {size}px; margin-top: 2px; margin-bottom: 2px; {extra}">{text}</p>'


def laboratory(f: Facts, s: dict[str, str]) -> str:
    """§7.8.2.1 b: the laboratory's name and address, and where the work was done."""
    lab, unset = f.lab, s["not_set"]
    name = f"<b>{esc(lab.name)}</b>" if lab.name.strip() else s["lab_not_set"]  # says where it is set
    pairs = [
        (s["lab_name"], name),
        (s["lab_address"], otext(lab.address, unset)),
        (s["lab_location"], otext(lab.location or lab.address, unset)),
        (s["lab_accreditation"], otext(lab.accreditation, unset)),
    ]
    return _h(s["sec_lab"]) + _pairs(pairs)


def item(f: Facts, s: dict[str, str], issue: Issue = DRAFT) -> str:
    """§7.8.2.1 e–h, §7.8.4.1: customer, the item (model, serial, board/firmware), the dates;
    the date of issue is the approval's (a draft is not issued)."""
    probe, ses = f.probe, f.session
    hw = [
        f"{s['board']} {esc(probe.board)}" if probe.board else "",
        f"{s['firmware']} {esc(probe.firmware)}" if probe.firmware else "",
    ]
    hw_text = ", ".join(h for h in hw if h) or s["not_reported"]
    pairs = [
        (s["customer"], otext(ses.customer, s["not_given"])),
        (s["probe_model"], esc(probe.model)),
        (s["serial"], f"<b>{esc(probe.serial)}</b>"),
        (s["board_firmware"], hw_text),
        (s["cal_date"], date_part(ses.started_utc)),
        (s["issue_date"], issued_text(issue, s)),
        (s["session_started"], utc_text(ses.started_utc)),
        (s["positions"], fnum(ses.positions, "d")),
    ]
    return _h(s["sec_item"]) + _pairs(pairs)


#: calibration positions of the standard plan (app.core.plan)
PLANNED_POSITIONS = 48


def deviations(f: Facts) -> list[tuple[str, dict[str, object]]]:
    """What departs from the method as planned: (code, params), formatted by each language."""
    out: list[tuple[str, dict[str, object]]] = []
    fit = f.cal.fit
    if fit.excluded:
        out.append(("dev_excluded", {"ids": ", ".join(fit.excluded)}))
    if fit.positions and len(fit.positions) < PLANNED_POSITIONS:
        out.append(("dev_missing", {"n": len(fit.positions), "planned": PLANNED_POSITIONS}))
    if not f.cal.verification:
        out.append(("dev_no_verification", {}))
    return out


def method(f: Facts, s: dict[str, str]) -> str:
    """§7.8.2.1 c: the method, the models it chose, the software, and any deviation."""
    m = f.cal.method
    hybrid = m.name == "hybrid"
    described = s["method_hybrid"] if hybrid else s["method_gradient"] if m.name == "paper-gradient" else esc(m.name)

    def model(t: TriadMethod) -> str:
        text = s.get(f"form_{t.form}", esc(t.form))
        return f"{text}, {s['degree']} {fnum(t.degree, 'd')}, {s['ridge']} {fnum(t.ridge, 'g')}"

    devs = deviations(f)
    dev_text = "; ".join(s[c].format(**p) for c, p in devs) if devs else s["dev_none"]
    pairs = [
        (s["method_name"], described),
        (s["solver"], s["solver_hybrid"] if hybrid else s["solver_gradient"]),
        (s["accelerometers"], model(m.accelerometer)),
        (s["magnetometers"], model(m.magnetometer)),
        (s["coupled"], s["yes"] if m.coupled_refinement else s["no"]),
        (s["software"], esc(f"{f.cal.software['name']} {f.cal.software['version']}")),
        (s["deviations"], dev_text),
    ]
    return _h(s["sec_method"]) + _pairs(pairs, cols=1)


def conformity(err: float | None, u: float | None, tol: float | None) -> str | None:
    """The guarded-acceptance verdict (ILAC-G8:09/2019, guard band w = U): 'pass' when
    |error| + U ≤ tolerance, 'fail' otherwise; None when there is nothing to decide."""
    if err is None or tol is None:
        return None
    return "pass" if abs(err) + (u or 0.0) <= tol else "fail"


def verification(f: Facts, s: dict[str, str]) -> str:
    """§7.8.2.1 l, §7.8.4.1 a: reference, measured, error and U (k = 2) per verification position."""
    rows, tol = f.cal.verification, f.tolerance
    if not rows:
        return _h(s["sec_results"]) + _p(s["ver_none"])
    z, a, t = s["zenith"], s["azimuth"], s["toolface_short"]
    u_k2 = s["u_k2"].replace(" = ", "&nbsp;=&nbsp;")  # "U" over "(k = 2)", never "(k =" over "2)"
    head = (
        f"<thead><tr>{_th(s['pos_short'], 'rowspan=2 align=left')}{_th(z, 'colspan=4')}{_th(a, 'colspan=4')}"
        f"{_th(t, 'colspan=2')}{_th(s['conformity'], 'rowspan=2')}</tr><tr>"
        + "".join(_th(x) for x in (s["ref_short"], s["meas_short"], s["error"], u_k2) * 2)
        + _th(s["meas_short"])
        + _th(u_k2)
        + "</tr></thead>"
    )
    body, verdicts = [], []
    for v in rows:
        vz = conformity(v.zenith_error_deg, v.u_zenith_error_deg, tol.verification_zenith_deg)
        va = conformity(v.azimuth_error_deg, v.u_azimuth_error_deg, tol.verification_azimuth_deg)
        verdict = None if vz is None and va is None else ("fail" if "fail" in (vz, va) else "pass")
        verdicts.append(verdict)
        cells = [
            onum(v.reference_zenith_deg, s, ".2f", "°"),
            onum(v.zenith_deg, s, ".2f", "°"),
            onum(v.zenith_error_deg, s, "+.3f", "°"),
            onum(v.u_zenith_error_deg, s, ".3f", "°"),
            onum(v.reference_azimuth_deg, s, ".2f", "°"),
            onum(v.azimuth_deg, s, ".2f", "°"),
            onum(v.azimuth_error_deg, s, "+.3f", "°"),
            onum(v.u_azimuth_error_deg, s, ".3f", "°"),
            onum(v.toolface_deg, s, ".2f", "°"),
            onum(v.u_toolface_deg, s, ".3f", "°"),
        ]
        color = PASS_COLOR if verdict == "pass" else FAIL_COLOR
        mark = (
            s["n_a"]
            if verdict is None
            else f'<span style="color: {color}; font-weight: bold;">{s["v_" + verdict]}</span>'
        )
        body.append(f"<tr>{_td(esc(v.id), 'left')}{''.join(_td(c) for c in cells)}{_td(mark, 'center')}</tr>")
    ez = max_abs([v.zenith_error_deg for v in rows])
    ea = max_abs([v.azimuth_error_deg for v in rows])
    mx = _p(f"<b>{s['max_abs']}:</b> {z} <b>{onum(ez, s, '.3f', '°')}</b>, {a} <b>{onum(ea, s, '.3f', '°')}</b>")
    note = _p(
        s["ver_note_u"] + (" " + s["n_a_note"] if any(s["n_a"] in b for b in body) else ""), 7.5, f"color: {KEY_COLOR};"
    )
    return (
        _h(s["sec_results"])
        + VERIFICATION_TABLE
        + head
        + "".join(body)
        + "</table>"
        + mx
        + note
        + decision_rule(tol, verdicts, s)
    )


def decision_rule(tol: ProbeModelTolerance, verdicts: list[str | None], s: dict[str, str]) -> str:
    """§7.8.6: the rule behind pass/fail, stated, and the statement of conformity."""
    rule = s["rule_text"].format(
        tz=fnum(tol.verification_zenith_deg, "g", "°"),
        ta=fnum(tol.verification_azimuth_deg, "g", "°"),
        model=esc(tol.model),
        source=esc(tol.source),
    )
    decided = [v for v in verdicts if v is not None]
    if not decided:
        verdict = s["conf_none"]
    elif all(v == "pass" for v in decided):
        verdict = f'<b style="color: {PASS_COLOR};">{s["conf_pass"]}</b>'
    else:
        verdict = f'<b style="color: {FAIL_COLOR};">{s["conf_fail"]}</b>'
    return (
        f'<h4 style="font-size: 9px; font-weight: bold; margin-top: 5px; margin-bottom: 1px;">{s["sec_rule"]}</h4>'
        + _p(rule)
        + _p(verdict)
    )


def _zenith_rows(rows: Sequence[ZenithU | ZenithRow], s: dict[str, str]) -> str:
    """Three rows, U of zenith, azimuth and toolface, over the zenith angles of `rows`."""
    return "".join(
        f"<tr>{_td(f'U, {s[label]}', 'left')}"
        + "".join(_td(onum(getattr(r, q), s, ".3f", "°")) for r in rows)
        + "</tr>"
        for q, label in ANGLE_LABELS
    )


def _band(text: str, n: int) -> str:
    """A table row across all `n` columns that says what the rows under it hold for."""
    return f'<tr><td colspan="{n}" style="font-size: 7.5px; color: {KEY_COLOR};">{text}</td></tr>'


def _deg_c(x: float, spec: str = ".1f") -> str:
    return fnum(x, spec, "&nbsp;°C")


def uncertainty_statement(f: Facts, s: dict[str, str]) -> str:
    """§7.8.4.1 a, 7.8.3.1 c: U with its coverage factor, how it depends on the attitude, and
    the board temperatures it holds for (with temperature terms: how it grows away from T₀)."""
    u = f.budget
    if u is None:
        return _h(s["sec_unc"]) + _p(s["unc_none"])
    ts = f.temperature_u
    head = (
        f"<tr>{_th(s['zenith_set'], 'align=left')}"
        + "".join(_th(fnum(r.zenith_deg, ".0f", "°")) for r in u.by_zenith)
        + "</tr>"
    )
    n = len(u.by_zenith) + 1
    if ts is not None and ts.reference_c is not None and ts.range_rows is not None:
        assert ts.min_c is not None and ts.max_c is not None
        # what holds over the calibrated range (at T₀ alone, as the solver's summary has it, U
        # is smaller: the T₀ column of the temperature table below)
        rng = s["unc_band_range"].format(lo=_deg_c(ts.min_c), hi=_deg_c(ts.max_c))
        body = _band(rng, n) + _zenith_rows(ts.range_rows, s)
    else:
        body = _zenith_rows(u.by_zenith, s)
    extra = (
        f"{s['unc_delta_alpha']} (u): {fnum(u.u_azimuth_offset_deg, '.3f', '°')}; "
        f"{s['unc_dip']} (u): {fnum(u.u_dip_deg, '.3f', '°')}"
    )
    return (
        _h(s["sec_unc"])
        + _p(s["unc_statement"].format(k=fnum(u.k, "g")))
        + TABLE
        + head
        + body
        + "</table>"
        + _p(s["unc_by_zenith_note"], 7.5, f"color: {KEY_COLOR};")
        + temperature_statement(f, s)
        + _p(extra, 8)
    )


def temperature_statement(f: Facts, s: dict[str, str]) -> str:
    """The board temperatures U holds for; with temperature terms, U at temperatures away
    from T₀ (app/core/temperature_u.py: the same budget, evaluated there)."""
    ts = f.temperature_u
    if ts is None or ts.min_c is None or ts.max_c is None:
        return _p(s["unc_temp_none"], 8)
    lo, hi = _deg_c(ts.min_c), _deg_c(ts.max_c)
    if ts.reference_c is None or not ts.table:
        return _p(s["unc_temp_range"].format(lo=lo, hi=hi), 8)
    t0 = ts.reference_c
    cols = ts.table

    def head_cell(a: AtTemperature) -> str:
        if a.temperature_c is None:
            return _th(s["unc_t_unknown"])
        text = _deg_c(a.temperature_c)
        if abs(a.temperature_c - t0) < 1e-6:
            text += "<br/>T₀"
        elif a.in_range:  # an end of the calibrated range
            text += "<br/>" + (s["min"] if a.temperature_c < t0 else s["max"])
        return _th(text)

    head = f"<tr>{_th(s['board_temperature'], 'align=left')}{''.join(head_cell(a) for a in cols)}</tr>"
    tops = [a.largest() for a in cols]
    rows = "".join(
        f"<tr>{_td(f'U, {s[label]}', 'left')}" + "".join(_td(onum(x[k], s, ".3f", "°")) for x in tops) + "</tr>"
        for k, (_q, label) in enumerate(ANGLE_LABELS)
    )
    return (
        _p(s["unc_temp_terms"].format(t0=_deg_c(t0, ".2f")))
        + TABLE
        + head
        + rows
        + "</table>"
        + _p(s["unc_temp_note"].format(lo=lo, hi=hi), 7.5, f"color: {KEY_COLOR};")
    )


def coordinates(lat: float | None, lon: float | None, s: dict[str, str]) -> str:
    if lat is None or lon is None:
        return s["not_given"]
    return (
        f"{abs(lat):.4f}° {s['lat_n'] if lat >= 0 else s['lat_s']}, "
        f"{abs(lon):.4f}° {s['lon_e'] if lon >= 0 else s['lon_w']}"
    )


def conditions(f: Facts, s: dict[str, str]) -> str:
    """§7.8.4.1 a: the conditions that influence the results."""
    site, t, cal = f.session.site, f.cal.temperature, f.cal
    temp = (
        s["temp_none"]
        if t is None
        else f"{fnum(t.min_c, '.1f')} … {fnum(t.max_c, '.1f')} °C (Δ {fnum(t.range_c, '.1f')} °C)"
    )
    pairs = [
        (s["temperature"], temp),
        (s["site"], otext(site.stand or site.name, s["not_given"])),
        (s["total_field"], onum(site.total_field_nt, s, ".0f", " " + s["nt"])),
        (s["dip_site"], onum(site.dip_deg, s, ".2f", "°")),
        (s["field_source"], otext(site.field_source, s["field_source_site"])),
        (s["coordinates"], coordinates(site.latitude_deg, site.longitude_deg, s)),
        (s["delta_alpha"], fnum(cal.azimuth_offset_deg, "+.3f", "°")),
        (s["fitted_dip"], fnum(cal.dip_deg, ".3f", "°")),
    ]
    return _h(s["sec_conditions"]) + _pairs(pairs)


def traceability(f: Facts, s: dict[str, str]) -> str:
    """§7.8.4.1, 6.5: the stand's and the quadrant's own certificates (from the stand profile)."""
    tr = f.budget.trace if f.budget is not None else None
    missing = s["cert_not_given"]
    # the shipped default's name is in English; a lab's own profile names itself
    pairs = [
        (s["stand_profile"], esc(tr.name) if tr is not None and tr.lab_copy else s["profile_default"]),
        (s["stand_cert"], otext(tr.stand_certificate if tr else None, missing)),
        (s["quadrant_cert"], otext(tr.quadrant_certificate if tr else None, missing)),
        (s["field_reference"], s["field_reference_text"]),
    ]
    return _h(s["sec_trace"]) + _pairs(pairs, cols=1)


def statements(s: dict[str, str], due: str | None) -> str:
    """§7.8.2.1 o (results relate only to the item), §7.8.2.2, §7.8.4.3 (no due date unless asked)."""
    out = _p(f"<b>{s['only_item']}</b>") + _p(s["no_partial"])
    if due:
        out += _p(s["recal_due"].format(date=due))
    return out


def signatures(f: Facts, s: dict[str, str], issue: Issue = DRAFT) -> str:
    """§7.8.2.1 p: who calibrated, and who approved the certificate — the approver the
    registry recorded (the name page 1 states too), never the lab settings' signatory in
    their place. A draft says it is not approved yet and names, where the lab settings give
    one, who is to approve it; it has nothing to sign."""
    line = "_" * 24
    lab = f.lab
    small = '<br/><span style="font-size: 7px;">{}</span>'
    calibrated = (
        f'<tr><td width="24%">{s["calibrated_by"]}</td><td width="30%">{esc(f.session.operator)}'
        f"{small.format(s['name'])}</td>"
        f'<td width="26%">{line}{small.format(s["signature"])}</td>'
        f"<td>{date_part(f.session.started_utc)}{small.format(s['date'])}</td></tr>"
    )
    if issue.draft:
        due = (
            "<br/>" + s["to_be_approved_by"].format(who=_signatory(lab.authorised_by, lab.authorised_title))
            if lab.authorised_by.strip() and f.cal.accepted  # a rejected calibration is approved by no one
            else ""
        )
        approved = (
            f'<tr><td style="padding-top: 12px;">{s["approved_by"]}</td>'
            f'<td colspan="3" style="padding-top: 12px;"><b>{s["not_approved_yet"]}</b>{due}</td></tr>'
        )
    else:
        assert issue.approved_by is not None and issue.approved_utc is not None
        # the lab's title belongs to its signatory: printed only when the approver is that person
        title = lab.authorised_title if same_person(issue.approved_by, lab.authorised_by) else ""
        # the title under the label, as a signature block reads: "Approved by / Head of …", name
        position = f'<br/><span style="font-size: 8px;">{esc(title.strip())}</span>' if title.strip() else ""
        approved = (
            f'<tr><td style="padding-top: 12px;">{s["approved_by"]}{position}</td>'
            f'<td style="padding-top: 12px;">{esc(issue.approved_by.strip())}{small.format(s["name"])}</td>'
            f'<td style="padding-top: 12px;">{line}{small.format(s["signature"])}</td>'
            f'<td style="padding-top: 12px;">{date_part(issue.approved_utc)}{small.format(s["date"])}</td></tr>'
        )
    return (
        f'<table width="100%" cellspacing="0" cellpadding="3" style="margin-top: 8px;">{calibrated}{approved}</table>'
    )


def _signatory(name: str, title: str) -> str:
    """A name, and its title after a comma where there is one (both escaped)."""
    return esc(name.strip()) + (f", {esc(title.strip())}" if title.strip() else "")


def same_person(a: str, b: str) -> bool:
    """Whether two typed names are the same (case and spacing aside)."""

    def norm(x: str) -> str:
        return " ".join(x.split()).casefold()

    return bool(norm(a)) and norm(a) == norm(b)


def annex_title(s: dict[str, str]) -> str:
    return _page_break(_h(s["sec_annex"])) + _p(s["annex_note"], 8, f"color: {KEY_COLOR};")


def budget(f: Facts, s: dict[str, str]) -> str:
    """The uncertainty budget: each component, its value, its law, how it entered, its share."""
    u = f.budget
    if u is None:
        return _h(s["sec_budget"]) + _p(s["unc_none"])
    # the widths keep "how it enters", the longest text, wide enough to read in a few lines
    widths = (15, 4, 9, 9, 9, 36, 6, 6, 6)
    heads = [
        (s["b_component"], "align=left"),
        (s["b_type"], ""),
        (s["b_value"], ""),
        (s["b_law"], ""),
        (s["b_u"], ""),
        (s["b_entered"], "align=left"),
        (s["b_share_z"], ""),
        (s["b_share_a"], ""),
        (s["b_share_t"], ""),
    ]
    head = "<tr>" + "".join(_th(h, f'{a} width="{w}%"') for (h, a), w in zip(heads, widths, strict=True)) + "</tr>"
    rows = []
    for c in u.components:
        per_c = c.key.endswith("per_c")
        # degrees to 4 places; a rate per °C and a fraction of the unit field in powers of ten
        value_spec = ".4f" if c.unit == "°" else ".1e"
        unit_text = s["per_c"] if per_c else ("°" if c.unit == "°" else "")
        rows.append(
            f"<tr>{_td(s.get('c_' + c.key, esc(c.key)), 'left')}{_td(esc(c.type), 'center')}"
            f"{_td(onum(c.value, s, value_spec, unit_text))}"
            f"{_td(s.get('law_' + c.distribution, esc(c.distribution)), 'center')}"
            f"{_td(onum(c.standard_uncertainty, s, value_spec, unit_text))}"
            f"{_td(s.get('how_' + c.entered, esc(c.entered)), 'left')}"
            + "".join(_td(onum(v, s, ".4f", "°")) for v in c.share)
            + "</tr>"
        )
    text = s["budget_note"].format(k=fnum(u.k, "g"))
    if f.cal.temperature_terms:
        text += " " + s["budget_note_temp"]
    note = _p(text, 7.5, f"color: {KEY_COLOR};")
    return _h(s["sec_budget"]) + '<table class="coef"' + TABLE[6:] + head + "".join(rows) + "</table>" + note


def residual_table(f: Facts, s: dict[str, str]) -> str:
    """Residuals per position, in plan order, in two columns of rows; the head row is
    repeated on the next page when the table runs over."""
    rows = f.cal.fit.positions
    if not rows:
        return ""
    head = f"{_th(s['ver_id'], 'align=left')}{_th(s['r_acc'])}{_th(s['r_az'])}{_th(s['r_field'])}{_th(s['r_dip'])}"

    def cells(p: FitPosition) -> str:
        mark = f' <span style="color: {FAIL_COLOR};">*</span>' if p.suspect else ""
        return (
            f"{_td(esc(p.id) + mark, 'left')}{_td(onum(p.accelerometer_residual, s, '+.1e'))}"
            f"{_td(onum(p.azimuth_residual_deg, s, '+.3f', '°'))}{_td(onum(p.total_field_residual, s, '+.1e'))}"
            f"{_td(onum(p.dip_residual_deg, s, '+.3f', '°'))}"
        )

    half = (len(rows) + 1) // 2
    body = "".join(
        f'<tr>{cells(rows[i])}<td width="2%"></td>{cells(rows[i + half]) if i + half < len(rows) else ""}</tr>'
        for i in range(half)
    )
    return (
        _h(s["sec_residuals"])
        + '<table class="coef"'
        + TABLE[6:]
        + f"<thead><tr>{head}<th></th>{head}</tr></thead>"
        + body
        + "</table>"
        + _p(s["residuals_note"], 7.5, f"color: {KEY_COLOR};")
    )


def data_files(f: Facts, s: dict[str, str], attached: list[str]) -> str:
    """The session's SHA-256 and the files attached to this PDF."""
    files = ", ".join(esc(a) for a in attached) if attached else s["none"]
    mono = f"<span style=\"font-family: 'DejaVu Sans Mono'; font-size: 7.5px;\">{esc(f.session_sha256)}</span>"
    return _h(s["sec_data"]) + _pairs(
        [(s["session_file"], esc(f.session.file)), (s["sha"], mono), (s["attached"], files)], cols=1
    )


def end(s: dict[str, str]) -> str:
    """A clear end (§7.8.2.1 d)."""
    return (
        f'<p align="center" style="font-size: 9px; font-weight: bold; margin-top: 10px;">'
        f"— {s['end_of_certificate']} —</p>"
    )

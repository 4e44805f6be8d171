"""HTML building blocks of the report: escaping, the page frame, figures, tables, bar charts."""

import csv
import html

STYLE = """
body{font-family:system-ui,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222}
h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:2em}
table{border-collapse:collapse;margin:.5em 0}
td,th{border:1px solid #ddd;padding:3px 8px;text-align:right;font-variant-numeric:tabular-nums}
th{background:#f4f4f4}td.l,th.l{text-align:left}
.pass{color:#07641d;font-weight:bold}.fail{color:#b00;font-weight:bold}
.thumbs{display:flex;flex-wrap:wrap;gap:6px}.thumbs figure{margin:0;text-align:center;font-size:.75em}
.thumbs img{background:repeating-conic-gradient(#ddd 0 25%,#fff 0 50%) 0 0/16px 16px;
border:1px solid #ccc;max-width:160px;max-height:160px}
figure.big img{max-width:320px;max-height:320px}figure.wide img{max-width:100%;max-height:none}
code{background:#f4f4f4;padding:0 3px}nav a{margin-right:1em}
"""


def esc(text):
    return html.escape(str(text), quote=True)


def page(title, body):
    return ('<!DOCTYPE html>\n<html lang="en"><head><meta charset="utf-8">\n<title>' +
            esc(title) + "</title>\n<style>" + STYLE + "</style></head><body>\n" + body +
            "\n</body></html>\n")


def verdict(ok):
    return '<span class=pass>pass</span>' if ok else '<span class=fail>FAIL</span>'


def figure(src, caption, kind="big"):
    """One picture with its caption; kind: big (320 px), wide (the page's width) or "" (thumb)."""
    cls = f" class={kind}" if kind else ""
    return f'<figure{cls}><img src="{esc(src)}" alt=""><figcaption>{caption}</figcaption></figure>'


def thumbs(figures):
    return '<div class=thumbs>' + "".join(figures) + '</div>\n'


def table(header, rows, left=1):
    """An HTML table; the first `left` columns are left-aligned text, numbers keep their format."""
    def cell(tag, i, v):
        cls = " class=l" if i < left else ""
        return f"<{tag}{cls}>{v}</{tag}>"
    out = "<table><tr>" + "".join(cell("th", i, h) for i, h in enumerate(header)) + "</tr>\n"
    for r in rows:
        out += "<tr>" + "".join(cell("td", i, v) for i, v in enumerate(r)) + "</tr>\n"
    return out + "</table>\n"


def number(v, fmt="{:.3g}"):
    try:
        return fmt.format(float(v))
    except (TypeError, ValueError):
        return esc(v)


def csv_rows(path):
    """The rows of a CSV file as dicts; [] when it cannot be read."""
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError:
        return []


def csv_table(path):
    """A CSV file as an HTML table, numbers with 3 significant digits; "" when unreadable."""
    rows = csv_rows(path)
    if not rows:
        return ""
    header = list(rows[0].keys())
    return table([esc(h) for h in header],
                 [[number(r[h]) for h in header] for r in rows], left=0)


def bar_chart(bars, unit, highlight=()):
    """A horizontal bar chart as inline SVG: one bar per (label, value), scaled to the largest."""
    row_h, label_w, bar_w = 18, 150, 260
    top = max([v for _, v in bars if v > 0] or [1.0])
    svg = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{label_w + bar_w + 70}" '
           f'height="{row_h * len(bars) + 6}" font-size="11" font-family="sans-serif">')
    for i, (label, value) in enumerate(bars):
        y = 3 + row_h * i
        w = bar_w * max(value, 0) / top
        colour = "#c0392b" if label in highlight else "#5b84b1"
        svg += (f'<text x="{label_w - 6}" y="{y + 12}" text-anchor="end">{esc(label)}</text>'
                f'<rect x="{label_w}" y="{y + 2}" width="{w:.1f}" height="{row_h - 5}" '
                f'fill="{colour}"/><text x="{label_w + w + 4:.1f}" y="{y + 12}">'
                f'{value:.2f}{esc(unit)}</text>')
    return svg + "</svg>"

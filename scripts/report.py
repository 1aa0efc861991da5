#!/usr/bin/python3
"""The page `evocpg report DIR` writes: one self-contained HTML file of a run, a sweep or an
experiment, its figures drawn with matplotlib and embedded as PNG data URIs, readable offline.

  scripts/report.py REPORT.json OUT.html

REPORT.json is what `evocpg report` gathers (experiments/cli/report_data.hpp): the numbers
`evocpg show --json` prints, the tables `evocpg export` writes (generations.csv), and for a
walking run the trace `evocpg trace RUN_DIR` writes of its best candidate's walk, drawn as
scripts/plot_walk.py draws it. With "refresh_s" the page reloads itself that often (`--watch`).
OUT.html is replaced whole, never left half-written.
"""
import base64
import datetime
import html
import io
import json
import os
import sys
import urllib.parse

from python_packages import pyplot

plt = pyplot()
import plot_convergence  # noqa: E402  (after pyplot(): both draw with Agg)
import plot_walk  # noqa: E402

FIGURE_DPI = 100
# Once the page has loaded, <body data-images="loaded"> when every image decoded (a data URI
# that does not is a broken figure), "incomplete" when one did not.
IMAGES_CHECK = """<script>
window.addEventListener("load", function () {
  var images = Array.prototype.slice.call(document.images);
  var loaded = images.filter(function (i) { return i.complete && i.naturalWidth > 0; });
  document.body.setAttribute("data-images-loaded", loaded.length + "/" + images.length);
  document.body.setAttribute("data-images",
                             loaded.length === images.length ? "loaded" : "incomplete");
});
</script>"""
STYLE = """
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1150px; color: #222;
       padding: 0 1em; }
h1 { font-size: 1.5em; margin-bottom: 0.2em; }
h2 { font-size: 1.2em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
h3 { font-size: 1.05em; }
p.meta { color: #555; margin-top: 0; }
table { border-collapse: collapse; margin: 0.5em 0; }
th, td { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: left; }
th { background: #f2f2f2; }
td.number { text-align: right; font-family: monospace; }
img { max-width: 100%; display: block; margin: 0.5em 0; }
figure { margin: 0.8em 0; }
figcaption { color: #555; font-size: 0.9em; }
.error { color: #a00; }
code { font-size: 0.95em; }
"""


def esc(value):
    return html.escape(str(value), quote=True)


def shown(value):
    """A number as the store holds it: a float in its shortest form that reads back to the
    same double (what `show --json` prints), - for none."""
    if value is None:
        return "-"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def figure(fig, alt):
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=FIGURE_DPI)
    plt.close(fig)
    return png_image(buffer.getvalue(), alt)


def png_image(data, alt):
    encoded = base64.b64encode(data).decode("ascii")
    return f'<img src="data:image/png;base64,{encoded}" alt="{esc(alt)}">'


def table(header, rows, attributes="", row_attributes=None):
    """rows: lists of cells, each (html, css class or None) or plain text; row_attributes:
    each row's attributes (e.g. ' class="point"'), when given."""
    out = [f"<table{attributes}>"]
    if any(header):
        out.append("<tr>" + "".join(f"<th>{esc(h)}</th>" for h in header) + "</tr>")
    for r, row in enumerate(rows):
        cells = []
        for cell in row:
            if isinstance(cell, tuple):
                content, css = cell
                cells.append(f'<td class="{css}">{content}</td>' if css else f"<td>{content}</td>")
            else:
                cells.append(f"<td>{esc(cell)}</td>")
        extra = row_attributes[r] if row_attributes else ""
        out.append(f"<tr{extra}>" + "".join(cells) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


def link(path, out, text=None):
    """A link to `path` relative to the page's own directory."""
    relative = os.path.relpath(path, os.path.dirname(os.path.abspath(out)))
    return f'<a href="{esc(urllib.parse.quote(relative))}">{esc(text or relative)}</a>'


def convergence_figure(csv_path, title):
    _, curves = plot_convergence.read_convergence(csv_path)
    return figure(plot_convergence.export_figure(curves, title=title), title)


def summary_rows(summary, state, planned):
    best = summary.get("best") or {}
    planned_text = f" of {planned} planned" if planned else ""
    return [
        ["state", (esc(state), None)],
        ["status (stored)", (f'<span id="status">{esc(summary["status"])}</span>', None)],
        ["generations", (f'<span id="generations">{summary["generations"]}</span>'
                         f"{esc(planned_text)}", "number")],
        ["evaluations", (f'<span id="evaluations">{summary["evaluations"]}</span>', "number")],
        ["best fitness", (f'<span id="best-fitness">{esc(shown(best.get("fitness")))}</span>',
                          "number")],
        ["termination", summary.get("termination") or "-"],
    ]


def statuses_section(statuses):
    if not statuses:
        return "<p>No evaluation yet.</p>"
    names = sorted(statuses, key=lambda name: (name != "ok", name))
    counts = [statuses[name] for name in names]
    total = sum(counts)
    rows = [[(esc(name), "status-name"),
             (f'<span class="count" data-status="{esc(name)}">{statuses[name]}</span>', "number"),
             (f"{100 * statuses[name] / total:.1f} %", "number")] for name in names]
    fig, ax = plt.subplots(figsize=(7, 0.6 + 0.45 * len(names)))
    colours = ["tab:green" if name == "ok" else "tab:red" for name in names]
    ax.barh(names, counts, color=colours)
    ax.invert_yaxis()
    for y, count in enumerate(counts):
        ax.text(count, y, f" {count}", va="center", fontsize=9)
    ax.set_xlabel("evaluations")
    ax.set_title("evaluations by status", fontsize=10)
    ax.grid(axis="x", alpha=0.3)
    fig.tight_layout()
    return (table(["status", "evaluations", "share"], rows, ' id="statuses"') +
            figure(fig, "evaluations by status"))


def best_walk_section(walk):
    if "error" in walk:
        return f'<p class="error">The best walk could not be traced: {esc(walk["error"])}</p>'
    text = (f"The walk of the best candidate's values (generation {walk.get('generation', '-')}, "
            f"candidate {walk.get('candidate', '-')}), {shown(walk['duration_s'])} s as the "
            f"run's config walks it, traced as <code>evocpg trace RUN_DIR</code> traces it: "
            f"{esc(walk['status'])}"
            f"{' (' + esc(walk['reason']) + ')' if walk['reason'] else ''}, f2 "
            f"{esc(shown(walk['fitness']))}.")
    trace = walk["trace_csv"]
    return (f"<p>{text}</p>" +
            figure(plot_walk.fig6_figure(trace), "pelvis trajectories of the best walk") +
            figure(plot_walk.fig7_figure([f"best candidate={trace}"],
                                         "Pelvis (COP) pitch and roll of the best walk"),
                   "pelvis pitch and roll of the best walk"))


def run_page(data, out):
    summary = data["summary"]
    sections = []
    if summary is None:
        sections.append("<p>No generation has been committed yet.</p>")
        return sections
    rows = summary_rows(summary, data["state"], data["planned_generations"])
    rows += [["objective", data["objective"]], ["config hash", data["config_hash"]],
             ["directory", data["directory"]]]
    sections.append("<h2>Summary</h2>" + table(["", ""], rows, ' id="summary"'))
    if data["best_parameters"]:
        parameter_rows = [[(esc(name), "name"), (esc(shown(value)), "value number")]
                          for name, value in data["best_parameters"]]
        sections.append("<h2>Best parameters</h2>" +
                        table(["parameter", "value"], parameter_rows, ' id="best-parameters"'))
    if summary["generations"] > 0:
        sections.append("<h2>Convergence</h2>" +
                        convergence_figure(data["generations_csv"],
                                           f"convergence of {os.path.basename(data['directory'])}"))
    sections.append("<h2>Evaluation statuses</h2>" + statuses_section(data["statuses"]))
    if "best_walk" in data:
        sections.append("<h2>Best walk</h2>" + best_walk_section(data["best_walk"]))
    return sections


def number_or_text(value):
    try:
        return float(value)
    except ValueError:
        return None


def best_against_swept(points, swept):
    """One panel per swept key: each point's best fitness at its value of the key."""
    fitted = [p for p in points if p["best_fitness"] is not None]
    if not fitted or not swept:
        return ""
    fig, axes = plt.subplots(1, len(swept), figsize=(min(4.5 * len(swept), 14), 4), sharey=True,
                             squeeze=False)
    best = [p["best_fitness"] for p in fitted]
    for ax, key in zip(axes[0], swept):
        values = [dict(p["values"])[key] for p in fitted]
        numbers = [number_or_text(v) for v in values]
        if all(n is not None for n in numbers):
            xs = numbers
            ticks = None
        else:
            order = list(dict.fromkeys(values))
            xs = [order.index(v) for v in values]
            ticks = order
        ax.scatter(xs, best, color="tab:blue", alpha=0.8, zorder=3)
        by_x = {}
        for x, b in zip(xs, best):
            by_x.setdefault(x, []).append(b)
        line = sorted(by_x)
        ax.plot(line, [sum(by_x[x]) / len(by_x[x]) for x in line], color="black",
                linewidth=1, label="mean over the other keys")
        if ticks is not None:
            ax.set_xticks(range(len(ticks)))
            ax.set_xticklabels(ticks, rotation=30)
        elif len(line) <= 12:
            # The values as the sweep wrote them (seed 1, not 1.0).
            ax.set_xticks(line)
            ax.set_xticklabels([values[xs.index(x)] for x in line])
        if plot_convergence.spans_decades(best):
            ax.set_yscale("log")
        ax.set_xlabel(key)
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("best fitness")
    if len(swept) > 1:
        axes[0][0].legend(fontsize=8)
    fig.suptitle("best fitness of each point against each swept value")
    fig.tight_layout()
    return figure(fig, "best fitness against each swept value")


def sweep_page(data, out):
    points = data["points"]
    swept = data["swept"]
    finished = sum(1 for p in points if p["status"] == "finished")
    sections = ["<h2>Summary</h2>" + table(["", ""], [
        ["state", data["state"]],
        ["points", (f'<span id="point-count">{len(points)}</span>', "number")],
        ["finished", (str(finished), "number")],
        ["directory", data["directory"]],
    ], ' id="summary"')]
    rows = []
    for p in points:
        values = dict(p["values"])
        planned = f" of {p['planned_generations']}" if p["planned_generations"] else ""
        row = [(esc(values[key]), "value") for key in swept]
        row += [(esc(p["state"]), "state"), (esc(p["status"]), "status"),
                (f'<span class="generations">{p["generations"]}</span>{esc(planned)}', "number"),
                (f'<span class="evaluations">{p["evaluations"]}</span>', "number"),
                (f'<span class="best-fitness">{esc(shown(p["best_fitness"]))}</span>', "number"),
                (link(os.path.join(data["directory"], p["run"]), out, p["run"]), "run")]
        rows.append(row)
    header = list(swept) + ["state", "status", "generations", "evaluations", "best fitness",
                            "run"]
    # Each point's row carries its directory, for a reader matching rows to runs.
    row_attributes = [f' class="point" data-run="{esc(p["run"])}"' for p in points]
    sections.append("<h2>Points</h2>" + table(header, rows, ' id="points"', row_attributes))
    against = best_against_swept(points, swept)
    if against:
        sections.append("<h2>Best fitness against the swept values</h2>" + against)
    if any(p["generations"] > 0 for p in points):
        title = "convergence of every point, labelled by its swept values"
        sections.append("<h2>Convergence of every point</h2>" +
                        convergence_figure(data["generations_csv"], title))
    return sections


def flattened(value, path=""):
    """(key path, scalar) of a JSON value, lists of scalars kept whole."""
    if isinstance(value, dict):
        for key, item in value.items():
            yield from flattened(item, f"{path}.{key}" if path else str(key))
    elif isinstance(value, list) and any(isinstance(item, (dict, list)) for item in value):
        for i, item in enumerate(value):
            yield from flattened(item, f"{path}[{i}]")
    elif isinstance(value, list):
        yield path, ", ".join(shown(item) for item in value)
    else:
        yield path, shown(value)


def experiment_summary(summary):
    parts = []
    for name, section in summary.items():
        rows = list(flattened(section))
        opened = " open" if len(rows) <= 30 else ""
        cells = [[key, (esc(value), "number")] for key, value in rows]
        parts.append(f"<details{opened}><summary><b>{esc(name)}</b> ({len(rows)} values)"
                     "</summary>" + table(["key", "value"], cells) + "</details>")
    return "\n".join(parts)


def experiment_page(data, out):
    sections = ["<h2>Summary</h2><p>From " + link(os.path.join(data["directory"], "summary.json"),
                                                    out, "summary.json") + ".</p>" +
                experiment_summary(data["summary"])]
    # Linked above, or this page itself.
    not_listed = {os.path.abspath(path) for path in (
        os.path.join(data["directory"], "summary.json"), out, out + ".tmp")}
    for group in data["groups"]:
        name = group["name"] or "(the directory itself)"
        parts = [f"<h2>{esc(name)}</h2>"]
        for path in group["figures"]:
            with open(path, "rb") as f:
                image = png_image(f.read(), os.path.basename(path))
            parts.append(f"<figure>{image}<figcaption>{link(path, out)}</figcaption></figure>")
        if group["runs"]:
            rows = []
            for run in group["runs"]:
                summary = run["summary"] or {}
                best = summary.get("best") or {}
                rows.append([(link(run["directory"], out, run["name"]), "run"),
                             (esc(run["state"]), "state"),
                             (esc(summary.get("generations", 0)), "number generations"),
                             (esc(summary.get("evaluations", 0)), "number evaluations"),
                             (esc(shown(best.get("fitness"))), "number best-fitness")])
            parts.append("<h3>Runs</h3>" + table(["run", "state", "generations", "evaluations",
                                                  "best fitness"], rows, ' class="runs"'))
            if any((run["summary"] or {}).get("generations", 0) > 0 for run in group["runs"]):
                parts.append(convergence_figure(group["generations_csv"],
                                                f"convergence of the runs of {name}"))
        files = [path for path in group["files"] if os.path.abspath(path) not in not_listed]
        if not (files or group["figures"] or group["runs"]):
            continue
        if files:
            parts.append("<h3>Files</h3><ul>" +
                         "".join(f"<li>{link(path, out)}</li>" for path in files) + "</ul>")
        sections.append("\n".join(parts))
    return sections


PAGES = {"run": run_page, "sweep": sweep_page, "experiment": experiment_page}


def page(data, out):
    kind = data["kind"]
    refresh = data.get("refresh_s")
    written = datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M:%S %Z")
    meta = f"{esc(kind)} {esc(data['state'])} · written {esc(written)}"
    if refresh:
        meta += f" · reloads every {refresh} s while the {esc(kind)} goes on"
    head = ['<!DOCTYPE html>', '<html lang="en">', "<head>", '<meta charset="utf-8">']
    if refresh:
        head.append(f'<meta http-equiv="refresh" content="{int(refresh)}">')
    title = f"evocpg report: {data['directory']}"
    head += [f"<title>{esc(title)}</title>", f"<style>{STYLE}</style>", "</head>"]
    body = [f'<body data-kind="{esc(kind)}" data-state="{esc(data["state"])}">',
            f"<h1>{esc(title)}</h1>", f'<p class="meta">{meta}</p>']
    body += PAGES[kind](data, out)
    body += [IMAGES_CHECK, "</body>", "</html>"]
    return "\n".join(head + body) + "\n"


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    with open(sys.argv[1]) as f:
        data = json.load(f)
    out = sys.argv[2]
    text = page(data, out)
    temporary = out + ".tmp"
    try:
        with open(temporary, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(temporary, out)
    except OSError as error:
        sys.exit(f"report.py: cannot write {out}: {error.strerror}")


if __name__ == "__main__":
    main()

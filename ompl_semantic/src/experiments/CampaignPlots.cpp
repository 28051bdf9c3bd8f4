#include "CampaignPlots.h"

#include <cstdlib>
#include <string>

#include "ompl_semantic/experiments/AtomicFile.h"
#include "CampaignDatabase.h"

namespace ompl_semantic::campaign
{
    namespace fs = std::filesystem;

    namespace
    {
        /** What drawPlots describes; argv: results.db, the campaign directory. */
        const char *kPlotScript = R"PY(
import json, os, sqlite3, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
db, out = sys.argv[1], sys.argv[2]
con = sqlite3.connect(db)
exps = con.execute("select id, name, timelimit from experiments order by id").fetchall()

def save(fig, name):
    fig.tight_layout()
    tmp = os.path.join(out, name + ".tmp.png")
    fig.savefig(tmp)
    os.replace(tmp, os.path.join(out, name + ".png"))
    plt.close(fig)

def runs_of(eid, column, limit):
    rows = con.execute("select p.name, r.%s, r.solved from runs r join plannerConfigs p on p.id = r.plannerid "
                       "where r.experimentid = ? order by p.id, r.id" % column, (eid,)).fetchall()
    names, data = [], {}
    for n, v, s in rows:
        n = n.replace("geometric_", "")
        if n not in data:
            names.append(n)
            data[n] = []
        if column == "time" and not s:
            v = limit
        if v is not None:
            data[n].append(max(float(v), 1e-4))
    return names, data

for column, label in (("time", "time (s)"), ("samples", "samples drawn")):
    fig, axes = plt.subplots(1, len(exps), figsize=(4.5 * len(exps), 4.2), squeeze=False)
    for ax, (eid, name, limit) in zip(axes[0], exps):
        names, data = runs_of(eid, column, limit)
        ax.boxplot([data[n] or [float("nan")] for n in names], labels=names)
        ax.set_yscale("log")
        ax.set_title(name)
        ax.set_ylabel(label + (" (unsolved at the limit)" if column == "time" else ""))
        ax.tick_params(axis="x", rotation=60)
    save(fig, column)

clearance = json.load(open(os.path.join(out, "clearance.json")))
points = [(clearance[name], eid, limit) for eid, name, limit in exps if name in clearance]
if len(set(c for c, _, _ in points)) >= 2:
    points.sort()
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.2))
    series = {}
    for c, eid, limit in points:
        names, data = runs_of(eid, "time", limit)
        solved = dict(con.execute("select p.name, avg(r.solved) from runs r join plannerConfigs p on p.id = r.plannerid "
                                  "where r.experimentid = ? group by p.name", (eid,)).fetchall())
        for n in names:
            t = sorted(data[n])
            med = t[len(t) // 2] if len(t) % 2 else 0.5 * (t[len(t) // 2 - 1] + t[len(t) // 2])
            series.setdefault(n, []).append((c, med, 100.0 * solved.get("geometric_" + n, solved.get(n, 0.0))))
    for n, pts in series.items():
        left.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=n)
        right.plot([p[0] for p in pts], [p[2] for p in pts], marker="o", label=n)
    left.set_yscale("log")
    left.set_xlabel("radial clearance (% of the object's width)")
    left.set_ylabel("median time (s), unsolved at the limit")
    right.set_xlabel("radial clearance (% of the object's width)")
    right.set_ylabel("solved runs (%)")
    right.set_ylim(-5, 105)
    for ax in (left, right):
        ax.invert_xaxis()
        ax.grid(True, alpha=0.3)
    right.legend(fontsize=8)
    save(fig, "clearance")
)PY";
    } // namespace

    bool drawPlots(const fs::path &dir)
    {
        const fs::path script = dir / "plot.py", db = dir / "results.db", statistics = dir / "statistics.txt";
        writeAtomically(script, kPlotScript);
        // Debian's interpreter, which python3-matplotlib belongs to, even when another python3 comes first.
        const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
        const std::string plot = python + " " + shellQuoted(script.string()) + " " + shellQuoted(db.string()) + " " +
                                 shellQuoted(dir.string()) + " >> " + shellQuoted(statistics.string()) + " 2>&1";
        return std::system(plot.c_str()) == 0;
    }
} // namespace ompl_semantic::campaign

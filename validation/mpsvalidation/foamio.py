"""Small readers for the OpenFOAM ASCII output of mpsFoam and interFoam cases.

Both solvers write the same formats (probes, fields, the lagrangian cloud,
logs), so one reader serves both:

    from mpsvalidation import foamio
    times = foamio.list_times(case)                  # ['0', '0.01', ...]
    pts, t, v = foamio.read_probes(case + "/postProcessing/wallPressure/0/p")
    c = foamio.read_cloud(case, "0.27")              # {'positions', 'celli',
                                                     #  'kind', 'p', 'U', ...}
    foamio.read_entry(case + "/constant/mpsProperties", "particleSpacing")
    foamio.execution_time(case + "/log.mpsFoam")     # (ExecutionTime, ClockTime)
    foamio.log_info(case, "mpsFoam")                 # the same, None if no log
    foamio.n_cells(case)                             # cells of the mesh
    foamio.particle_counts(case)                     # {fluid, wall, dummy, total}

Only the ASCII write format is read (both tutorials write ascii); a binary
file raises ValueError.  numpy only.

For a quick look at a case:  python3 -m mpsvalidation.foamio CASE
"""

import gzip
import os
import re
import sys

import numpy as np

__all__ = ["list_times", "read_probes", "read_field", "read_cloud",
           "read_entry", "execution_time", "log_info", "n_cells",
           "particle_counts"]

_NUMBER = re.compile(r"^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")


def _is_time_name(name):
    return bool(_NUMBER.match(name))


def list_times(case_dir, cloud=None):
    """Time directory names of a case, sorted by value.

    With `cloud`, only times holding lagrangian/<cloud>/positions.
    """
    names = []
    for name in os.listdir(case_dir):
        path = os.path.join(case_dir, name)
        if not (_is_time_name(name) and os.path.isdir(path)):
            continue
        if cloud and not os.path.isfile(
                os.path.join(path, "lagrangian", cloud, "positions")):
            continue
        names.append(name)
    return sorted(names, key=float)


# ----------------------------------------------------------------- probes ---

_PROBE = re.compile(r"#\s*Probe\s+\d+\s*\(([^)]*)\)(.*)")


def _restart_segments(path):
    """The files a probe-type function object wrote for one run and its
    restarts: path is .../postProcessing/NAME/START/FILE, and each restart
    writes .../NAME/<its start time>/FILE.  [(start, file)] in start
    order; path alone when its folder is not a time."""
    folder, name = os.path.split(path)
    parent, start = os.path.split(folder)
    if not (_is_time_name(start) and os.path.isdir(parent)):
        return [(None, path)]
    segments = [(float(t), os.path.join(parent, t, name)) for t in list_times(parent)]
    segments = [seg for seg in segments if os.path.isfile(seg[1])]
    return segments or [(None, path)]


def _read_probe_file(path):
    """(points, lost flags, rows) of one probes file."""
    points, lost, rows = [], [], []
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                m = _PROBE.match(line)
                if m:
                    points.append([float(v) for v in m.group(1).split()])
                    lost.append("not found" in m.group(2).lower())
                continue
            if not line.strip():
                continue
            rows.append([float(v) for v in
                         line.replace("(", " ").replace(")", " ").split()])
    return points, lost, rows


def read_probes(path):
    """Parse an OpenFOAM probes file (scalar or vector/tensor field).

    Returns (points [nProbe x 3], times [nt], values) with values
    [nt x nProbe] for a scalar field and [nt x nProbe x nComponents]
    otherwise.  A run restarted from a later time writes its probes to
    postProcessing/NAME/<that time>/: those files are joined on, each
    replacing the rows of the ones before it from its start time on (as a
    restart replaces the run's later writes).  Rows of a restarted run that
    repeat earlier times are dropped (the later row wins); probes marked
    "Not Found" come back NaN.
    """
    points, lost, rows = [], [], []
    for start, file in _restart_segments(path):
        p, l, r = _read_probe_file(file)
        if start is not None:
            rows = [row for row in rows if row[0] < start]
        if not points:
            points, lost = p, l
        rows += r
    if not rows:
        return np.array(points, ndmin=2), np.empty(0), np.empty((0, len(points)))
    ncol = len(rows[0])
    rows = [r for r in rows if len(r) == ncol]  # a truncated last line
    data = np.array(rows)
    # Keep the last row written for each time (a restart rewrites them).
    _, keep = np.unique(data[::-1, 0], return_index=True)
    data = data[::-1][keep]
    times = data[:, 0]
    values = data[:, 1:]
    n = len(points)
    if n and values.shape[1] != n:
        values = values.reshape(len(times), n, -1)
    lost = np.array(lost, dtype=bool)
    if lost.any():
        values = values.astype(float)
        values[:, lost] = np.nan
    return np.array(points, ndmin=2), times, values


# ----------------------------------------------------------- field files ---

def _strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def _split_header(text):
    """(header dict of simple entries, the text after the FoamFile block)."""
    m = re.search(r"\bFoamFile\s*\{", text)
    if not m:
        return {}, text
    end = text.index("}", m.end())
    header = dict(re.findall(r"(\w+)\s+([^;]*);", text[m.end():end]))
    return header, text[end + 1:]


def _parse_list(body, header, path):
    """The values of an OpenFOAM List in ASCII: N(...) or N{value}."""
    m = re.match(r"\s*(\d+)\s*([({])", body)
    if not m:
        raise ValueError("%s: no list found (expected 'N (' or 'N{')" % path)
    n = int(m.group(1))
    rest = body[m.end():]
    is_label = "label" in header.get("class", "")
    dtype = np.int64 if is_label else float
    if m.group(2) == "{":
        value = rest[:rest.index("}")]
        v = np.array(value.replace("(", " ").replace(")", " ").split(),
                     dtype=float)
        out = np.tile(v, (n, 1))
        if v.size == 1:
            out = out[:, 0]
        return out.astype(dtype)
    close = rest.rindex(")")
    tokens = rest[:close].replace("(", " ").replace(")", " ").split()
    if n == 0:
        return np.empty(0, dtype=dtype)
    if len(tokens) % n:
        raise ValueError("%s: %d numbers for %d entries"
                         % (path, len(tokens), n))
    out = np.array(tokens, dtype=float).reshape(n, -1)
    if out.shape[1] == 1:
        out = out[:, 0]
    return out.astype(dtype)


def read_field(path):
    """Values of an ASCII IOField / IOList file (np.ndarray, N or N x k)."""
    with open(path) as f:
        text = f.read()
    header, body = _split_header(text)
    if header.get("format", "ascii").strip() != "ascii":
        raise ValueError("%s: format %s, only ascii is read"
                         % (path, header.get("format")))
    return _parse_list(_strip_comments(body), header, path)


def read_cloud(case_dir, time_name, cloud="mpsCloud",
               fields=("kind", "p", "U", "n", "id")):
    """Particles of a Lagrangian cloud at one written time.

    Returns a dict of numpy arrays: 'positions' [N x 3], 'celli' [N] (cell
    the particle was in, -1 if none) and each of `fields` that was written
    (missing ones are left out).  All in the cloud's particle order.
    """
    folder = os.path.join(case_dir, str(time_name), "lagrangian", cloud)
    pos = read_field(os.path.join(folder, "positions"))
    pos = np.asarray(pos, dtype=float).reshape(len(pos), -1)
    out = {"positions": pos[:, :3]}
    if pos.shape[1] > 3:
        out["celli"] = pos[:, 3].astype(np.int64)
    for name in fields:
        path = os.path.join(folder, name)
        if not os.path.isfile(path):
            continue
        v = read_field(path)
        if len(v) != len(pos):
            raise ValueError("%s: %d values for %d particles"
                             % (path, len(v), len(pos)))
        out[name] = v
    return out


def cloud_by_id(case_dir, time_name, cloud="mpsCloud"):
    """{id: (x y position, kind)} of a cloud at one written time: runs whose
    particles are stored in different orders (serial and decomposed, a
    restart) compared particle by particle."""
    c = read_cloud(case_dir, time_name, cloud, fields=("kind", "id"))
    return {int(i): (x, int(k)) for i, x, k in zip(c["id"], c["positions"][:, :2], c["kind"])}


def largest_gap(a, b):
    """The largest distance [m] between a particle of cloud `b` and its twin
    (the same id) in `a`; both as cloud_by_id returns them."""
    return max(float(np.hypot(*(a[i][0] - b[i][0]))) for i in b)


# ------------------------------------------------------ dictionaries, logs ---

def read_entry(path, keyword, default=None):
    """The value text of a top-level `keyword value;` entry (first match).

    Returns a float when the value is a number, else the stripped string;
    `default` (or KeyError) when absent.
    """
    with open(path) as f:
        text = _strip_comments(f.read())
    m = re.search(r"(?m)^\s*%s\s+([^;{}]*);" % re.escape(keyword), text)
    # An optional include after the entry (#includeIfPresent / #sinclude,
    # the tutorials' constant/particleSpacing of Allrun -coarse) overrides it
    # when its file exists and holds the keyword, as OpenFOAM reads it
    for inc in re.finditer(r'(?m)^\s*#(?:includeIfPresent|sinclude)\s+"([^"]+)"', text):
        included = os.path.join(os.path.dirname(path), inc.group(1))
        if (not m or inc.start() > m.start()) and os.path.isfile(included):
            try:
                return read_entry(included, keyword)
            except KeyError:
                pass
    if not m:
        if default is not None:
            return default
        raise KeyError("%s: no entry %s" % (path, keyword))
    value = m.group(1).strip()
    return float(value) if _NUMBER.match(value) else value


_EXEC = re.compile(r"ExecutionTime\s*=\s*([-+.\deE]+)\s*s"
                   r"(?:\s+ClockTime\s*=\s*([-+.\deE]+)\s*s)?")


def execution_time(log_path):
    """(ExecutionTime, ClockTime) in s from the last such line of a log.

    A log that goes on after a restart (the restarted run's output appended:
    its ExecutionTime starts again from zero) counts every segment: each
    time the value falls, the segment before it is added.
    (None, None) if the log has none; ClockTime None if not on that line.
    """
    last = None
    done_cpu, done_clock = 0.0, 0.0
    with open(log_path, errors="replace") as f:
        for line in f:
            if "ExecutionTime" in line:
                m = _EXEC.search(line)
                if m:
                    if last is not None and float(m.group(1)) < float(last.group(1)):
                        done_cpu += float(last.group(1))
                        done_clock += float(last.group(2)) if last.group(2) else 0.0
                    last = m
    if last is None:
        return None, None
    clock = done_clock + float(last.group(2)) if last.group(2) else None
    return done_cpu + float(last.group(1)), clock


def log_info(case, solver):
    """(ExecutionTime, ClockTime) of case/log.<solver>; (None, None) when
    there is no log."""
    path = os.path.join(case, "log." + solver)
    if not os.path.isfile(path):
        return None, None
    return execution_time(path)


def n_cells(case):
    """Cell count from log.subsetMesh (a mesh cut out of a background, as
    tutorials/interFoam/caissonOnMound and solitaryRunup are: blockMesh's
    count is the background's), log.blockMesh or the polyMesh owner header
    (plain or .gz); None when none of them says."""
    subset = os.path.join(case, "log.subsetMesh")
    if os.path.isfile(subset):
        with open(subset, errors="replace") as f:
            m = re.search(r"Subset (\d+) of \d+ cells", f.read())
        if m:
            return int(m.group(1))
    candidates = [(open, os.path.join(case, "log.blockMesh"))]
    for name in ("owner", "owner.gz"):
        path = os.path.join(case, "constant", "polyMesh", name)
        candidates.append((gzip.open if name.endswith(".gz") else open, path))
    for opener, path in candidates:
        if not os.path.isfile(path):
            continue
        with opener(path, "rt", errors="replace") as f:
            for i, line in enumerate(f):
                m = re.search(r"nCells:\s*(\d+)", line)
                if m:
                    return int(m.group(1))
                if i > 200:
                    break
    return None


def cloud_name(case):
    """The case's cloud: constant/mpsProperties' cloudName (mpsCloud by
    default, as mpsFoam reads it)."""
    return str(read_entry(os.path.join(case, "constant", "mpsProperties"), "cloudName", "mpsCloud"))


def particle_counts(case):
    """{fluid, wall, dummy, total} from the first written cloud ({} when no
    cloud is written)."""
    cloud = cloud_name(case)
    times = list_times(case, cloud)
    if not times:
        return {}
    kind = read_cloud(case, times[0], cloud, fields=("kind",))["kind"]
    k = np.bincount(kind, minlength=3)
    return dict(fluid=int(k[0]), wall=int(k[1]), dummy=int(k[2]),
                total=int(kind.size))


def _main(argv):
    case = argv[1] if len(argv) > 1 else "."
    times = list_times(case)
    print("times:", len(times), times[:3], "...", times[-3:])
    clouds = sorted({c for t in times for c in
                     (os.listdir(os.path.join(case, t, "lagrangian"))
                      if os.path.isdir(os.path.join(case, t, "lagrangian"))
                      else [])})
    for c in clouds:
        ct = list_times(case, c)
        d = read_cloud(case, ct[-1], c)
        print("cloud %s at %s:" % (c, ct[-1]),
              ", ".join("%s %s" % (k, v.shape) for k, v in d.items()))
    pp = os.path.join(case, "postProcessing")
    for root, _, files in os.walk(pp):
        for name in files:
            path = os.path.join(root, name)
            with open(path, errors="replace") as f:
                if not f.readline().startswith("# Probe"):
                    continue
            pts, t, v = read_probes(path)
            print("probes %s: %d points, %d times, values %s, max %.4g"
                  % (os.path.relpath(path, case), len(pts), len(t), v.shape,
                     np.nanmax(v) if v.size else np.nan))


if __name__ == "__main__":
    _main(sys.argv)

"""Reading the curves.csv files that `ilpo run` and `ilpo sweep` write, and the statistics over
seeds that the plotting and table scripts share (mean and a 95% confidence interval)."""
import csv
import math

# Methods whose return does not depend on interactions (their curve is flat by construction).
REFERENCE_METHODS = ("expert", "bc", "random")

# Two-sided 95% quantiles of Student's t for 1..30 degrees of freedom (the normal's 1.96 after).
T_975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
         2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064,
         2.060, 2.056, 2.052, 2.048, 2.045, 2.042]

FIXED_COLUMNS = ("env", "method", "seed", "interactions", "return_mean")


class BadInput(Exception):
    pass


def t_quantile(dof):
    return T_975[dof - 1] if dof <= len(T_975) else 1.96


def mean_and_halfwidth(values):
    n = len(values)
    mean = sum(values) / n
    if n < 2:
        return mean, 0.0
    var = sum((v - mean) ** 2 for v in values) / (n - 1)
    return mean, t_quantile(n - 1) * math.sqrt(var / n)


def read_rows(path):
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            header = reader.fieldnames or []
            missing = [c for c in FIXED_COLUMNS if c not in header]
            if missing:
                raise BadInput(f"{path}: missing column(s) {', '.join(missing)}; "
                               "expected a curves.csv written by ilpo run or ilpo sweep")
            rows = []
            for line, row in enumerate(reader, start=2):
                try:
                    row["interactions"] = int(row["interactions"])
                    row["return_mean"] = float(row["return_mean"])
                except (TypeError, ValueError):
                    raise BadInput(f"{path}:{line}: interactions/return_mean are not numbers")
                rows.append(row)
    except OSError as e:
        raise BadInput(f"{path}: {e.strerror}")
    if not rows:
        raise BadInput(f"{path}: no rows")
    return header, rows


def swept_columns(header):
    """A sweep's merged CSV puts its swept keys between `run` and `env`."""
    if "run" not in header:
        return []
    start, end = header.index("run") + 1, header.index("env")
    return [c for c in header[start:end] if c not in ("method", "env.name")]


def varying_columns(rows, columns):
    """The columns that take more than one value within some panel: a case key that is constant
    per environment (e.g. ilpo.epochs) does not tell curves apart, a swept |Z| does."""
    varying = []
    for c in columns:
        values = {}
        for row in rows:
            values.setdefault(row["env"], set()).add(row.get(c, ""))
        if any(len(v) > 1 for v in values.values()):
            varying.append(c)
    return varying


def group_label(row, columns):
    parts = [row["method"]]
    if row["method"] in REFERENCE_METHODS:
        return row["method"]  # one reference line per panel, whatever else was swept
    for c in columns:
        if c != "method" and row.get(c, "") != "":
            parts.append(f"{c.split('.')[-1]}={row[c]}")
    return ", ".join(parts)

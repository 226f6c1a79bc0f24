"""The command line of the scripts that read the figures campaign's committed table (figures.py, claims.py):
--table, the seed-averaged table they read, and --out, what they write."""
import argparse
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TABLE = os.path.join(ROOT, "results", "paper-figures.csv")


def parse_args(doc, out):
    """The arguments of a script whose usage is `doc` and whose output is `out` by default."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--table", default=TABLE, help="the campaign's table (default: %(default)s)")
    ap.add_argument("--out", default=out, help="where to write (default: %(default)s)")
    return ap.parse_args()

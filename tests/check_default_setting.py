#!/usr/bin/python3
"""The shipped defaults are the accuracy campaign's chosen setting (results/accuracy/campaign.py, DEFAULT):
config/default.toml resolves to config/fidelity.toml with that setting's overrides, key for key, so that the
knob "default" of results/accuracy-vs-speed.csv measured what the presets run.
    check_default_setting.py GRAINDRAG"""
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "results", "accuracy"))
import campaign  # noqa: E402


def resolved(binary, config, sets):
    cmd = [binary, "config", os.path.join(ROOT, "config", config)]
    for s in sets:
        cmd += ["--set", s]
    return subprocess.run(cmd, check=True, capture_output=True, text=True).stdout


binary = sys.argv[1]
overrides = campaign.SETTINGS[campaign.DEFAULT][2]
default = resolved(binary, "default.toml", [])
fidelity = resolved(binary, "fidelity.toml", overrides)
if default != fidelity:
    import difflib
    sys.stdout.writelines(difflib.unified_diff(fidelity.splitlines(True), default.splitlines(True),
                                               f"fidelity.toml + {campaign.DEFAULT}", "default.toml"))
    sys.exit(f"config/default.toml is not config/fidelity.toml with the setting {campaign.DEFAULT!r} "
             f"({' '.join(overrides)}): set campaign.DEFAULT to the setting the defaults are")
print(f"default.toml = fidelity.toml + {campaign.DEFAULT} ({' '.join(overrides)})")

"""Resident memory of a running process, for the reliability tools
(tools/soak.py, tools/dds-chaos.py; docs/reliability.md)."""


def rss_kb(pid):
    """VmRSS of process `pid` in kB, or 0 once it is gone."""
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        pass
    return 0

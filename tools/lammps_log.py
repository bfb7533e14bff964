"""What the benchmark and analysis tools read from LAMMPS output (a log file
or the screen): the loop timings, the memory per rank, the time step. One
reader, so that every tool reads a log the same way.
"""
import re
from collections import namedtuple

Loop = namedtuple("Loop", "seconds procs steps atoms")

_LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")
_MEMORY = re.compile(r"Per MPI rank memory allocation \(min/avg/max\) = (\S+) \| (\S+) \| (\S+) Mbytes")
_TIMESTEP = re.compile(r"^timestep\s+([-+0-9.eE]+)\s*$", re.M)


def loops(text):
    """Every run's loop timing, in order."""
    return [Loop(float(m[1]), int(m[2]), int(m[3]), int(m[4])) for m in _LOOP.finditer(text)]


def memory_per_rank(text):
    """(min, avg, max) MB per rank of the last run."""
    found = _MEMORY.findall(text)
    return tuple(float(v) for v in found[-1]) if found else None


def time_step(text):
    """The last timestep command echoed in a log."""
    found = _TIMESTEP.findall(text)
    return float(found[-1]) if found else None

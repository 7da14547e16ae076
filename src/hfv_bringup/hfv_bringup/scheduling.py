"""Scheduling of the graph's processes: SCHED_FIFO priorities, niceness and CPU pinning.

Why each choice: docs/graph.md (speed section) has the measurements behind them.
"""
from __future__ import annotations

import os
from pathlib import Path

#: The reference is off the critical path (it publishes far ahead): lower CPU priority.
#: The recorder is not lowered: the run ends only when it has written everything, and once
#: it lags, catching up is slow.
NICE = {"reference": 10}
#: The nodes of the plant -> controllers -> plant round trip run SCHED_FIFO where the system
#: permits it (threads inherit it, so Fast DDS's receive threads too): lower latency and
#: fewer late commands in realtime, a faster lockstep flight. They block between messages
#: (no busy loop). Not for --composed in lockstep: its one process always has work and
#: would hold a core. --no-rt-priority turns it off.
RT_NODES = ("plant", "velocity_controller", "altitude_controller", "composed")
RT_PRIORITY = 10
#: Fast DDS threads left at normal priority: the asynchronous writer thread resends what a
#: reader missed, and retries at once while that reader's queue is full; at SCHED_FIFO it
#: spun and starved the recorder it waited for (a run that never ended).
NORMAL_PRIORITY_THREADS = ("dds.asyn",)
#: The recorder runs SCHED_FIFO below the round trip: it never delays a step, but no
#: ordinary process can starve it while the round trip waits.
RECORDER_PRIORITY = 5


def cpu_assignment(cpus) -> dict:
    """node -> CPU for the lockstep round trip (plant -> both controllers -> plant), from the
    CPUs run_graph may use.

    Why: each node's Python thread and its Fast DDS receive threads then share one CPU (a
    message handed from the receive thread to the executor wakes a thread on the same CPU),
    and the two controllers, which answer the same state, run side by side. On 2 CPUs the
    plant shares the first with the velocity controller: it is idle while they compute.
    Recorder and reference stay free (pinned beside the round trip they were slower, or
    starved). With fewer than 2 CPUs: no pinning. Measurements: docs/graph.md.
    """
    cpus = sorted(cpus)
    if len(cpus) < 2:
        return {}
    plant, velocity, altitude = "plant", "velocity_controller", "altitude_controller"
    if len(cpus) == 2:
        return {plant: cpus[0], velocity: cpus[0], altitude: cpus[1]}
    return {plant: cpus[0], velocity: cpus[1], altitude: cpus[2]}


def threads(pid: int) -> list:
    """Thread ids of a process (empty once it has exited)."""
    try:
        return [int(t) for t in os.listdir(f"/proc/{pid}/task")]
    except OSError:
        return []


def set_priority(pid: int, rt_priority: int = 0, nice: int = 0) -> bool:
    """Every thread of the process (Fast DDS's receive threads too, not those of
    NORMAL_PRIORITY_THREADS) to SCHED_FIFO ``rt_priority``, or niced by ``nice``; False
    if SCHED_FIFO was refused (EPERM).

    Called once the child is ready, not at its start: its imports and discovery then run
    at normal priority, so that SCHED_FIFO children busy importing on 2 cores do not
    starve run_graph and the other children (a slower start-up: docs/graph.md).
    """
    tids = threads(pid)
    ok = bool(tids)
    for tid in tids:
        try:
            if rt_priority and thread_name(pid, tid).startswith(NORMAL_PRIORITY_THREADS):
                continue
            if rt_priority:
                os.sched_setscheduler(tid, os.SCHED_FIFO, os.sched_param(rt_priority))
            elif nice:
                os.setpriority(os.PRIO_PROCESS, tid, nice)
        except ProcessLookupError:  # a thread that has just ended
            pass
        except PermissionError:  # no CAP_SYS_NICE / RLIMIT_RTPRIO: stays SCHED_OTHER
            ok = False
    return ok

def thread_name(pid: int, tid: int) -> str:
    try:
        return Path(f"/proc/{pid}/task/{tid}/comm").read_text().strip()
    except OSError:
        return ""

def pin(pid: int, cpu: int) -> None:
    """Every thread of the process to one CPU."""
    for tid in threads(pid):
        try:
            os.sched_setaffinity(tid, {cpu})
        except OSError:  # a thread that has just ended, or a CPU taken away meanwhile
            pass

def scheduling(pid: int) -> dict:
    """How the process's threads are scheduled: counts, SCHED_FIFO priorities, names of the
    threads that are not SCHED_FIFO, nice values, the CPUs they may run on."""
    n_threads = fifo = 0
    sets = {"fifo_priorities": set(), "not_fifo": set(), "nice": set(), "cpus": set()}
    for tid in threads(pid):
        try:
            is_fifo = os.sched_getscheduler(tid) == os.SCHED_FIFO
            prio = os.sched_getparam(tid).sched_priority
            nice = os.getpriority(os.PRIO_PROCESS, tid)
            cpus = os.sched_getaffinity(tid)
        except OSError:
            continue
        n_threads += 1
        fifo += is_fifo
        if is_fifo:
            sets["fifo_priorities"].add(prio)
        else:
            sets["not_fifo"].add(thread_name(pid, tid))
        sets["nice"].add(nice)
        sets["cpus"] |= cpus
    return {"threads": n_threads, "fifo": fifo, **{key: sorted(values) for key, values in sets.items()}}


def apply(children, config) -> tuple[dict, bool]:
    """Once every child is ready: the round trip SCHED_FIFO (and in lockstep pinned to
    CPUs), the recorder SCHED_FIFO below it, the reference niced. Returns each child's
    scheduling and whether SCHED_FIFO was refused."""
    refused = False
    for c in children:
        refused |= not apply_one(c, config)
    return {c.name: scheduling(c.pid) for c in children}, refused


def apply_one(c, config) -> bool:
    """One child's priority and CPU as ``apply`` sets them (also for a restarted node, once it
    is ready); False if SCHED_FIFO was refused."""
    prio = RT_PRIORITY if config.rt_priority and (config.realtime or not config.composed) else 0
    ok = True
    if c.name in RT_NODES and prio:
        ok = set_priority(c.pid, rt_priority=prio)
    elif c.name == "recorder" and prio:
        set_priority(c.pid, rt_priority=RECORDER_PRIORITY)
    elif NICE.get(c.name):
        set_priority(c.pid, nice=NICE[c.name])
    pins = cpu_assignment(os.sched_getaffinity(0)) if config.cpu_pinning else {}
    if c.name in pins:
        pin(c.pid, pins[c.name])
    return ok


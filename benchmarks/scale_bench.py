#!/usr/bin/python3
"""Distributed evaluation at scale on one machine: N `evocpg worker` processes serve runs of
the sleep benchmark objective (configs/benchmarks/sleep.yaml), whose evaluations sleep a
duration drawn from the task's seed and compute nothing, so a 2-core machine can host 64
workers' worth of evaluation time. Reports numbers; asserts nothing.

For each generation size (candidates; each of --parts tasks) it prints the efficiency T_ideal / T_actual of the generations after
the first (the first one waits for the workers to join), where T_ideal is the sum of the
generation's sleeps over the evaluation slots (workers x threads) and T_actual its wall time
in the run store; beside it (`packed`) T_pack / T_actual, T_pack being the makespan of the
generation's tasks (with --parts, each part's sleep, candidate by candidate and part by part,
the order the master hands them out) put in that order each onto the earliest free slot at
no cost: greedy list scheduling, the best an evaluator that does not know the task lengths
in advance can do (a slot's prefetched second task and the backup copies of stragglers can
beat it a little), so the distance from 1 there is the evaluator's own cost; and (`bound`)
T_ideal / T_pack, the efficiency in-order packing itself reaches: what the task lengths
allow. Then the master's CPU per task (all its threads, between its first and
its last reported generation: ask, tell and the store's commit included) and share of one
core, the tasks/s it sustained, and the workers' memory (VmRSS, median and largest).

  benchmarks/scale_bench.py                          # 64 workers on loopback, 20-200 ms
  benchmarks/scale_bench.py --netns 8                # 8 network namespaces x 8 workers,
                                                     # unicast peers, master in its own
  benchmarks/scale_bench.py --min-ms 0 --max-ms 0 --tasks 1024 --workers 16 --slots 8
                                                     # what the master sustains
  benchmarks/scale_bench.py --set evaluator.backups=true      # any config override
  benchmarks/scale_bench.py --sweep-points 8 --concurrent 4   # an `evocpg sweep` of 8 seeds
  benchmarks/scale_bench.py --tasks 64 --parts 8     # 64 candidates of 8 sleeps each, every
                                                     # sleep a task (as scenario walks are)

A sweep's points overlap, so its efficiency is taken over the window between the first and
the last generation the master reports, counting the work of every generation but the first
reported one. Every process and namespace the benchmark creates is removed when it ends, also
on an error or a signal. --netns needs root and iproute2's `ip`.
"""

import argparse
import csv
import os
import random
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

SOURCE = Path(__file__).resolve().parent.parent
# A progress line, after the run's name when a sweep runs several points at once.
PROGRESS = re.compile(r"^(?:\S+: )?\[?[#.]*\]?\s*gen\s+(\d+)/(\d+)")


class Cleanup:
    """Processes (each in a session of its own, killed as a group) and network namespaces,
    removed in reverse order of creation whatever ends the benchmark."""

    def __init__(self, ip):
        self.ip = ip
        self.processes = []
        self.namespaces = []

    def spawn(self, arguments, log, env):
        process = subprocess.Popen(arguments, stdout=log, stderr=subprocess.STDOUT, env=env,
                                   start_new_session=True)
        self.processes.append(process)
        return process

    def stop(self, process, grace=10.0):
        if process.poll() is None:
            try:
                os.killpg(process.pid, signal.SIGTERM)
            except ProcessLookupError:
                pass
        try:
            process.wait(timeout=grace)
        except subprocess.TimeoutExpired:
            try:
                os.killpg(process.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            process.wait()

    def add_namespace(self, name):
        run([self.ip, "netns", "add", name])
        self.namespaces.append(name)
        run([self.ip, "-n", name, "link", "set", "lo", "up"])

    def close(self):
        # Workers first get SIGTERM all at once, so that they leave together.
        for process in self.processes:
            if process.poll() is None:
                try:
                    os.killpg(process.pid, signal.SIGTERM)
                except ProcessLookupError:
                    pass
        deadline = time.monotonic() + 10
        for process in reversed(self.processes):
            self.stop(process, max(0.1, deadline - time.monotonic()))
        self.processes.clear()
        for name in reversed(self.namespaces):
            # A process left inside would keep the namespace alive after `ip netns delete`.
            pids = subprocess.run([self.ip, "netns", "pids", name], capture_output=True,
                                  text=True).stdout.split()
            for pid in pids:
                try:
                    os.kill(int(pid), signal.SIGKILL)
                except (ProcessLookupError, ValueError):
                    pass
            subprocess.run([self.ip, "netns", "delete", name], capture_output=True)
        self.namespaces.clear()


def run(arguments):
    result = subprocess.run(arguments, capture_output=True, text=True)
    if result.returncode != 0:
        raise RuntimeError(" ".join(arguments) + " failed: " + result.stderr.strip())
    return result.stdout


def find_ip():
    for directory in ["/usr/sbin", "/sbin"] + os.environ.get("PATH", "").split(":"):
        candidate = Path(directory or ".") / "ip"
        if os.access(candidate, os.X_OK):
            return str(candidate)
    return None


def peers_config(addresses):
    xml = (SOURCE / "configs" / "dds" / "peers.xml").read_text()
    begin = xml.rfind("<Peers>") + len("<Peers>")  # the header comment names it too
    end = xml.find("</Peers>")
    peers = "".join(f'\n        <Peer Address="{a}"/>' for a in addresses)
    return xml[:begin] + peers + "\n      " + xml[end:]


def cpu_ns(pid):
    """User and system time of `pid`, exited threads included, in ns (clock-tick resolution:
    a generation's delta is summed over several generations)."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except FileNotFoundError:
        return 0
    fields = text[text.rindex(")") + 2:].split()  # the command name may hold spaces
    ticks = int(fields[11]) + int(fields[12])  # utime, stime
    return ticks * 1_000_000_000 // os.sysconf("SC_CLK_TCK")


def rss_kib(pid):
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    except FileNotFoundError:
        pass
    return None


def worker_pids(cleanup, workers):
    """The evocpg processes behind the worker handles (`ip netns exec` execs in place)."""
    return [w.pid for w in workers if w.poll() is None]


def packed_makespan(durations, slots):
    """Task order onto the earliest free slot, with no overhead: the master dispatches in
    batch order to whichever worker has a free slot. `durations` are the tasks' own (a
    candidate's parts are tasks of their own), in the order they are handed out."""
    free = [0.0] * slots
    for d in durations:
        i = min(range(slots), key=free.__getitem__)
        free[i] += d
    return max(free)


def read_store(evocpg, run_dir, scratch, parts):
    """Each generation's wall time, and its tasks' sleeps in the order the master hands them
    out: candidate by candidate, and within a candidate of several parts part by part (each
    recorded as its evaluation's metric part.<k>.sleep_s)."""
    out = Path(tempfile.mkdtemp(dir=scratch, prefix="export-"))
    run([evocpg, "export", str(run_dir), "--csv", str(out)])
    with open(out / "generations.csv") as f:
        generations = {int(r["generation"]): float(r["wall_time_s"]) for r in csv.DictReader(f)}
    sleeps = {}
    with open(out / "evaluations.csv") as f:
        for r in csv.DictReader(f):
            if r["status"] != "ok":
                raise RuntimeError(f"{run_dir}: evaluation {r['generation']}/{r['candidate']} "
                                   f"is {r['status']}: {r['reason']}")
            if parts == 1:
                tasks = [float(r["sleep_s"])]
            elif f"part.{parts - 1}.sleep_s" in r:
                tasks = [float(r[f"part.{k}.sleep_s"]) for k in range(parts)]
            else:
                raise RuntimeError(f"{run_dir}: no part.<k>.sleep_s metrics; this evocpg does "
                                   "not record the sleep of each part")
            sleeps.setdefault(int(r["generation"]), []).append((int(r["candidate"]), tasks))
    return generations, {g: [t for _, tasks in sorted(v) for t in tasks]
                         for g, v in sleeps.items()}


class Master:
    """`evocpg run` or `evocpg sweep`, with the time and the master's CPU at each generation
    it reports."""

    def __init__(self, arguments, log_path, env):
        self.log = open(log_path, "w")
        self.process = subprocess.Popen(arguments, stdout=subprocess.PIPE,
                                        stderr=subprocess.STDOUT, env=env, text=True,
                                        start_new_session=True, bufsize=1)
        self.marks = []  # (generations committed, monotonic time, master CPU ns)
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self):
        for line in self.process.stdout:
            now = time.monotonic()
            match = PROGRESS.match(line.strip())
            if match:
                self.marks.append((int(match.group(1)), now, cpu_ns(self.process.pid)))
            self.log.write(line)
            self.log.flush()

    def wait(self, timeout):
        try:
            status = self.process.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(self.process.pid, signal.SIGKILL)
            self.process.wait()
            raise RuntimeError(f"the master did not finish within {timeout:g} s (a worker that "
                               "never joined? see its log)")
        finally:
            self.reader.join(timeout=5)
            if not self.reader.is_alive():
                self.log.close()
        return status


def start_workers(args, cleanup, env, scratch, namespaces):
    workers = []
    for i in range(args.workers):
        command = [args.evocpg, "worker", "--domain", str(args.domain), "--slots",
                   str(args.slots), "--threads", str(args.threads)]
        if namespaces:
            command = [cleanup.ip, "netns", "exec", namespaces[i % len(namespaces)]] + command
        log = open(scratch / f"worker-{i}.log", "w")
        workers.append(cleanup.spawn(command, log, env))
        log.close()
    return workers


def make_network(args, cleanup, scratch):
    """A bridge in the master's namespace, as a switch with the master on it; each host's
    namespace has one end of a veth pair, the other end a port of the bridge."""
    tag = f"evocpg-sb{os.getpid()}"
    master = f"{tag}-m"
    cleanup.add_namespace(master)
    net = "10.213.9."
    run([cleanup.ip, "-n", master, "link", "add", "br0", "type", "bridge"])
    run([cleanup.ip, "-n", master, "addr", "add", net + "1/24", "dev", "br0"])
    run([cleanup.ip, "-n", master, "link", "set", "br0", "up"])
    hosts = []
    for h in range(1, args.netns + 1):
        host = f"{tag}-h{h}"
        cleanup.add_namespace(host)
        port = f"to-h{h}"
        run([cleanup.ip, "-n", host, "link", "add", "eth0", "type", "veth", "peer", "name",
             port, "netns", master])
        run([cleanup.ip, "-n", master, "link", "set", port, "master", "br0", "up"])
        run([cleanup.ip, "-n", host, "addr", "add", f"{net}{1 + h}/24", "dev", "eth0"])
        run([cleanup.ip, "-n", host, "link", "set", "eth0", "up"])
        hosts.append(host)
    xml = scratch / "peers.xml"
    xml.write_text(peers_config([f"{net}{1 + h}" for h in range(args.netns + 1)]))
    return master, hosts, xml


def write_config(args, scratch, tasks):
    population = tasks // 2
    lines = [f"# the generated config of scale_bench.py: generations of {tasks} tasks",
             "objective: sleep", "seed: 1", "sleep:", f"  min_ms: {args.min_ms}",
             f"  max_ms: {args.max_ms}", f"  spread: {args.spread}", f"  parts: {args.parts}",
             "qea:",
             f"  population: {population}", "  observations: 2",
             f"  generations: {args.generations - 1}"]
    if args.sweep_points:
        seeds = ", ".join(str(s) for s in range(1, args.sweep_points + 1))
        lines += ["sweep:", "  grid:", f"    seed: [{seeds}]"]
    path = scratch / f"sleep-{tasks}.yaml"
    path.write_text("\n".join(lines) + "\n")
    return path


def measure(args, cleanup, env, scratch, dds_config, master_ns, tasks, workers, slots):
    config = write_config(args, scratch, tasks)
    out = scratch / f"run-{tasks}"
    overrides = ["evaluator.kind=dds", f"evaluator.domain={args.domain}",
                 f"evaluator.min_workers={args.workers}", f"evaluator.dds_config={dds_config}"]
    overrides += args.set
    command = [args.evocpg, "sweep" if args.sweep_points else "run", str(config), "--out",
               str(out)]
    if args.concurrent:
        command += ["--concurrent", str(args.concurrent)]
    command += overrides
    if master_ns:
        command = [cleanup.ip, "netns", "exec", master_ns] + command
    master = Master(command, scratch / f"master-{tasks}.log", env)
    cleanup.processes.append(master.process)
    status = master.wait(timeout=args.timeout)
    if status != 0:
        raise RuntimeError(f"the master exited with {status}; see {scratch}/master-{tasks}.log")
    rss = [r for r in (rss_kib(pid) for pid in worker_pids(cleanup, workers)) if r]

    stores = sorted(p.parent for p in out.rglob("run.sqlite"))
    per_generation = []
    all_sleeps = []
    for store in stores:
        walls, sleeps = read_store(args.evocpg, store, scratch, args.parts)
        for g in sorted(walls):
            all_sleeps.append(sum(sleeps[g]))
            if g == 0:
                continue
            ideal = sum(sleeps[g]) / slots
            pack = packed_makespan(sleeps[g], slots)
            per_generation.append((ideal / walls[g], pack / walls[g], ideal / pack))
    marks = master.marks
    if len(marks) < 2:
        raise RuntimeError("the master reported fewer than 2 generations")
    elapsed = marks[-1][1] - marks[0][1]
    cpu = (marks[-1][2] - marks[0][2]) * 1e-9
    counted = len(marks) - 1
    result = {
        "tasks": tasks,
        "generations": counted,
        "master_cpu_us_per_task": 1e6 * cpu / (counted * tasks * args.parts),
        "master_cpu_share": cpu / elapsed,
        "tasks_per_s": counted * tasks * args.parts / elapsed,
        "rss_median_mib": statistics.median(rss) / 1024 if rss else float("nan"),
        "rss_max_mib": max(rss) / 1024 if rss else float("nan"),
    }
    if args.sweep_points:
        # The window opens at the first reported generation: one generation's work is outside.
        ideal = statistics.mean(all_sleeps) * counted / slots
        result["efficiency"] = ideal / elapsed
        result["efficiency_min"] = result["efficiency"]
        result["packed"] = float("nan")
        result["bound"] = float("nan")
    else:
        result["efficiency"] = statistics.median(e for e, _, _ in per_generation)
        result["efficiency_min"] = min(e for e, _, _ in per_generation)
        result["packed"] = statistics.median(p for _, p, _ in per_generation)
        result["bound"] = statistics.median(b for _, _, b in per_generation)
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--evocpg", default=str(SOURCE / "build" / "experiments" / "evocpg"))
    parser.add_argument("--workers", type=int, default=64)
    parser.add_argument("--slots", type=int, default=2, help="tasks a worker holds at once")
    parser.add_argument("--threads", type=int, default=1, help="evaluations a worker runs")
    parser.add_argument("--netns", type=int, default=0,
                        help="network namespaces the workers are spread over (0: loopback)")
    parser.add_argument("--tasks", default="64,256,1024", help="tasks per generation, a list")
    parser.add_argument("--generations", type=int, default=6,
                        help="generations per run, the first not counted")
    parser.add_argument("--min-ms", type=float, default=20)
    parser.add_argument("--max-ms", type=float, default=200)
    parser.add_argument("--spread", default="uniform", choices=["uniform", "log_uniform"])
    parser.add_argument("--parts", type=int, default=1,
                        help="sleeps a candidate is made of, each a task (as scenario walks are)")
    parser.add_argument("--sweep-points", type=int, default=0,
                        help="run an `evocpg sweep` of this many seeds instead of one run")
    parser.add_argument("--concurrent", type=int, default=0,
                        help="points of the sweep run at once (`evocpg sweep --concurrent`)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="a config override for the master, e.g. evaluator.backups=true")
    parser.add_argument("--domain", type=int, default=random.randint(1, 200))
    parser.add_argument("--timeout", type=float, default=1800, help="s per master run")
    parser.add_argument("--keep", action="store_true", help="keep the logs and run stores")
    args = parser.parse_args()
    if args.concurrent and not args.sweep_points:
        parser.error("--concurrent needs --sweep-points")
    sizes = [int(t) for t in args.tasks.split(",")]
    if any(t < 2 or t % 2 for t in sizes):
        parser.error("--tasks: even counts of at least 2 (QEA population x 2 observations)")

    ip = find_ip()
    if args.netns and (ip is None or os.geteuid() != 0):
        parser.error("--netns needs root and iproute2's `ip`")
    cleanup = Cleanup(ip)
    # A signal ends the benchmark through the same cleanup as an error.
    for number in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(number, lambda n, _: sys.exit(128 + n))
    scratch = Path(tempfile.mkdtemp(prefix="evocpg-scale-"))
    failed = True
    try:
        env = dict(os.environ)
        master_ns = None
        if args.netns:
            master_ns, hosts, xml = make_network(args, cleanup, scratch)
            where = f"{args.netns} network namespaces, unicast peers"
        else:
            hosts = []
            xml = SOURCE / "configs" / "dds" / "loopback.xml"
            where = "loopback"
        env["CYCLONEDDS_URI"] = f"file://{xml}"
        slots = args.workers * args.threads
        workers = start_workers(args, cleanup, env, scratch, hosts)
        print(f"{args.workers} workers ({where}), {args.slots} slots and {args.threads} "
              f"thread(s) each; tasks {args.min_ms:g}-{args.max_ms:g} ms {args.spread}; "
              f"overrides {' '.join(args.set) or 'none'}"
              + (f"; sweep of {args.sweep_points} points, {args.concurrent or 1} at once"
                 if args.sweep_points else ""))
        print(f"{'tasks':>6} {'gens':>5} {'efficiency':>10} {'(min)':>6} {'packed':>7} "
              f"{'bound':>6} "
              f"{'master us/task':>14} {'master CPU':>10} {'tasks/s':>8} "
              f"{'worker RSS MiB':>15}", flush=True)
        for tasks in sizes:
            r = measure(args, cleanup, env, scratch, str(xml), master_ns, tasks,
                        workers, slots)
            print(f"{r['tasks']:>6} {r['generations']:>5} {r['efficiency']:>10.3f} "
                  f"{r['efficiency_min']:>6.3f} {r['packed']:>7.3f} {r['bound']:>6.3f} "
                  f"{r['master_cpu_us_per_task']:>14.1f} {100 * r['master_cpu_share']:>9.1f}% "
                  f"{r['tasks_per_s']:>8.0f} {r['rss_median_mib']:>7.1f} ({r['rss_max_mib']:.1f})",
                  flush=True)
        failed = False
    finally:
        cleanup.close()
        if args.keep or failed:
            print(f"logs and stores kept in {scratch}")
        else:
            shutil.rmtree(scratch, ignore_errors=True)


if __name__ == "__main__":
    main()

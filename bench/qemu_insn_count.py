#!/usr/bin/env python3
"""Counts the guest instructions a program executes under qemu-user, for architectures where
valgrind does not run (aarch64 under qemu) or does not decode the code (AVX-512).

Method: run qemu with `-d in_asm,exec,nochain`. `in_asm` prints every translation block (TB) with
its guest instructions when it is translated; `exec` with `nochain` prints one "Trace" line every
time a TB runs. Executed instructions = sum over Trace lines of the instruction count of that TB
(its latest translation). Per-query counts come from the difference of two runs (Q1 and Q2
queries), so start-up and data generation cancel. The log goes through a named pipe and is
counted as it is written, so a run of a few hundred million instructions (a tracker frame is
tens of millions; the log would be gigabytes) needs no disk.

usage: qemu_insn_count.py <qemu> [qemu args...] -- <program> [args...] <Q1> <Q2>
  (the program is run twice, with Q1 and with Q2 appended as its last argument)
"""
import os
import re
import subprocess
import sys
import tempfile

TRACE = re.compile(r"^Trace \d+: 0x[0-9a-f]+ \[[0-9a-f]+/([0-9a-f]+)/")
INSN = re.compile(r"^0x([0-9a-f]+):")


def count(qemu, command, queries):
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "qemu.log")
        os.mkfifo(log)
        run = subprocess.Popen(qemu + ["-d", "in_asm,exec,nochain", "-D", log] + command + [str(queries)],
                               stdout=subprocess.DEVNULL)
        sizes, total, tb_pc, tb_len = {}, 0, None, 0
        with open(log, errors="replace") as f:
            for line in f:
                if line.startswith("IN:"):
                    tb_pc, tb_len = None, 0
                    continue
                m = INSN.match(line)
                if m:
                    if tb_pc is None:
                        tb_pc = int(m.group(1), 16)
                    tb_len += 1
                    sizes[tb_pc] = tb_len
                    continue
                m = TRACE.match(line)
                if m:
                    total += sizes.get(int(m.group(1), 16), 0)
        if run.wait() != 0:
            raise subprocess.CalledProcessError(run.returncode, run.args)
        return total


def main():
    sep = sys.argv.index("--")
    qemu, command, (q1, q2) = sys.argv[1:sep], sys.argv[sep + 1:-2], sys.argv[-2:]
    c1, c2 = count(qemu, command, int(q1)), count(qemu, command, int(q2))
    per = (c2 - c1) / (int(q2) - int(q1))
    print(f"{' '.join(command[1:])}: {c1} insns with {q1} queries, {c2} with {q2}: {per:.0f} per query")


if __name__ == "__main__":
    main()

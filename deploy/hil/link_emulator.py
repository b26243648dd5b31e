#!/usr/bin/env python3
"""A lossy, delayed point-to-point link in user space, for kernels without tc netem.

Two TUN devices, NAME0 and NAME1, made in this namespace (the caller moves each into its
host's namespace and addresses it); every IP packet written into one comes out of the other
after DELAY_MS, or is dropped with probability LOSS_PERCENT / 100, independently each way,
as `tc qdisc add ... netem loss LOSS% delay DELAYms` on both ends of a veth pair would do.
Only loss and a constant delay: no jitter, reordering, duplication or rate limit.

    link_emulator.py NAME LOSS_PERCENT DELAY_MS SEED    prints "ready" once both devices exist

Runs until SIGTERM or until a device goes away (its namespace was removed).
"""
import collections
import fcntl
import os
import random
import select
import signal
import struct
import sys
import time

TUNSETIFF = 0x400454CA
IFF_TUN, IFF_NO_PI = 0x0001, 0x1000


def open_tun(name):
    fd = os.open("/dev/net/tun", os.O_RDWR | os.O_NONBLOCK)
    fcntl.ioctl(fd, TUNSETIFF, struct.pack("16sH", name.encode(), IFF_TUN | IFF_NO_PI))
    return fd


def main():
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    name, loss, delay_s, seed = sys.argv[1], float(sys.argv[2]) / 100.0, float(sys.argv[3]) / 1000.0, int(sys.argv[4])
    rng = random.Random(seed)
    fds = [open_tun(name + "0"), open_tun(name + "1")]
    # Packets in flight, per direction (0: written into NAME0, leaving by NAME1): (due, bytes).
    # A constant delay keeps each queue in arrival order.
    queues = [collections.deque(), collections.deque()]
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(0))
    print("ready", flush=True)
    while True:
        now = time.monotonic()
        for side in (0, 1):
            q = queues[side]
            while q and q[0][0] <= now:
                try:
                    os.write(fds[1 - side], q.popleft()[1])
                except (BlockingIOError, OSError):
                    pass  # the receiving device is full or not up yet: lost, as on a real link
        due = [q[0][0] for q in queues if q]
        timeout = max(0.0, min(due) - now) if due else 1.0
        try:
            readable, _, _ = select.select(fds, [], [], timeout)
        except InterruptedError:
            continue
        for fd in readable:
            side = fds.index(fd)
            while True:
                try:
                    packet = os.read(fd, 65536)
                except BlockingIOError:
                    break
                except OSError:
                    return 0  # the device is gone with its namespace
                if rng.random() >= loss:
                    queues[side].append((time.monotonic() + delay_s, packet))


if __name__ == "__main__":
    sys.exit(main())

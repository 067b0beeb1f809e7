"""The measuring clients' scheduling (pose_latency.py, socket_limits.py). A client that needs its POSEs on
time runs SCHED_FIFO like the daemon's own CAN->POSE path; on a busy two-core machine a SCHED_OTHER reader
otherwise measures how long the kernel keeps it waiting, not the daemon. When the kernel refuses, the client
says so and measures as SCHED_OTHER."""
import os


def add_argument(parser):
    parser.add_argument("--client-priority", type=int, default=10,
                        help="SCHED_FIFO priority of this measuring client (0: stay SCHED_OTHER)")


def apply(priority):
    """Asks for SCHED_FIFO `priority`; returns what this process got, e.g. 'SCHED_FIFO 10'."""
    if priority <= 0:
        return "SCHED_OTHER"
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(priority))
        return f"SCHED_FIFO {priority}"
    except OSError as e:
        return f"SCHED_OTHER (SCHED_FIFO {priority} refused: {e.strerror})"

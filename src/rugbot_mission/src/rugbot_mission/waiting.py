"""Waiting on a condition in simulated time, with a wall-clock bound for a simulator that stalls."""

import time

import rospy


def wait_until(condition, sim_timeout, wall_timeout, lock=None, poll=0.02):
    """Polls condition() (holding `lock` when one is given) and returns True once it holds.

    Returns False after `sim_timeout` simulated seconds, counted from the first time the clock
    runs (a simulator still loading publishes 0), after `wall_timeout` wall seconds, or on
    shutdown."""
    wall_end = time.time() + wall_timeout
    sim_end = None
    while not rospy.is_shutdown() and time.time() < wall_end:
        if lock is None:
            held = condition()
        else:
            with lock:
                held = condition()
        if held:
            return True
        now = rospy.Time.now().to_sec()
        if now > 0:
            sim_end = sim_end or now + sim_timeout
            if now > sim_end:
                break
        time.sleep(poll)
    return False

#!/usr/bin/env python3
"""rostest: the autonomy on the full simulated stack, one scenario per .test file (~scenario).

The checker is the operator: it starts the autonomy, answers victims, stops it and teleoperates.
Waits are on sim time with wall-clock deadlines; nothing sleeps for a result.
"""
import collections
import math
import threading
import time
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry
from rugbot_msgs.msg import AutonomyState, AutonomyTrace, SimEvent, TrackCommand, VictimArray, Victim
from rugbot_msgs.srv import ConfirmVictim
from std_srvs.srv import Trigger
from rugbot_mission import world_geometry
from rugbot_mission.waiting import wait_until

EVENT_NAMES = {SimEvent.COLLISION: "collision", SimEvent.FALL: "fall", SimEvent.TIP_OVER: "tip-over"}


class Scenario(unittest.TestCase):
    def setUp(self):
        self.lock = threading.Lock()
        self.truth = None
        self.state = None
        self.trace = None
        self.victims = []
        self.events = []
        self.winners = {}        # behaviour -> cycles it won
        self.recent = collections.deque(maxlen=30)  # the last 3 s of cycles, for failure messages
        self.cmds = []           # (sim time of arrival, TrackCommand), the last few seconds
        self.path_length = 0.0
        self._last_xy = None
        # The models the robot drives onto (ramps, steps): touching one side-on is climbing, as
        # the mission's scorecard counts it, not a collision.
        world = rospy.get_param("~world", "")
        self.driven_on = world_geometry.driven_on(world) if world else set()
        self.subs = [
            rospy.Subscriber("sim/ground_truth", Odometry, self._on_truth),
            rospy.Subscriber("sim/events", SimEvent, self._on_event),
            rospy.Subscriber("autonomy/state", AutonomyState, self._keep("state")),
            rospy.Subscriber("autonomy/trace", AutonomyTrace, self._on_trace),
            rospy.Subscriber("track_cmd", TrackCommand, self._on_cmd),
            rospy.Subscriber("victims", VictimArray, lambda m: self._set("victims", list(m.victims))),
        ]
        self.teleop_pub = rospy.Publisher("teleop/track_cmd", TrackCommand, queue_size=1)
        self.wait_for(lambda: self.truth is not None and self.state is not None, "ground truth and autonomy/state", 120)
        rospy.wait_for_service("autonomy/start", 60)
        self.start = rospy.ServiceProxy("autonomy/start", Trigger)
        self.stop = rospy.ServiceProxy("autonomy/stop", Trigger)
        self.sim_sleep(2.0)  # sensors and the first map

    def tearDown(self):
        for s in self.subs:
            s.unregister()

    # --- subscriptions
    def _set(self, name, value):
        with self.lock:
            setattr(self, name, value)

    def _keep(self, name):
        return lambda msg: self._set(name, msg)

    def _on_truth(self, m):
        with self.lock:
            self.truth = m
            xy = (m.pose.pose.position.x, m.pose.pose.position.y)
            if self._last_xy is not None:
                self.path_length += math.hypot(xy[0] - self._last_xy[0], xy[1] - self._last_xy[1])
            self._last_xy = xy

    def _on_event(self, m):
        if m.type == SimEvent.COLLISION and m.what.split("::")[0] in self.driven_on:
            return
        with self.lock:
            self.events.append("%s %s at %.1f s" % (EVENT_NAMES.get(m.type, "?"), m.what, m.header.stamp.to_sec()))

    def _on_trace(self, m):
        with self.lock:
            self.trace = m
            if m.winner:
                self.winners[m.winner] = self.winners.get(m.winner, 0) + 1
            if self.truth is not None:
                p = self.truth.pose.pose
                q = p.orientation
                yaw = math.degrees(math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z)))
                self.recent.append("%.1f %s%s%s (%.2f, %.2f) at (%.2f, %.2f, %.0f deg) [%s]" % (
                    m.header.stamp.to_sec(), m.winner, " guarded" if m.guarded else "", " blocked" if m.blocked else "",
                    m.left, m.right, p.position.x, p.position.y, yaw, ",".join(m.flags_set)))

    def _on_cmd(self, m):
        with self.lock:
            self.cmds.append((rospy.Time.now().to_sec(), m))
            del self.cmds[:-200]

    # --- helpers
    def now(self):
        return rospy.Time.now().to_sec()

    def wait_for(self, condition, what, sim_timeout, wall_timeout=None):
        """Waits until condition() holds (under the lock); fails after sim_timeout sim seconds."""
        if wait_until(condition, sim_timeout, wall_timeout or 4.0 * sim_timeout + 30.0, lock=self.lock, poll=0.01):
            return
        with self.lock:
            self.fail("timed out waiting for " + what + "\nthe last cycles:\n" + "\n".join(self.recent))

    def sim_sleep(self, seconds):
        end = [None]

        def passed():
            end[0] = end[0] or self.now() + seconds
            return self.now() >= end[0]
        self.wait_for(passed, "sim time to pass", seconds + 1.0)

    def position(self):
        p = self.truth.pose.pose.position
        return p.x, p.y

    def assert_safe(self):
        with self.lock:
            self.assertEqual(self.events, [], "the simulator saw: " + "; ".join(self.events) +
                             "\nthe last cycles:\n" + "\n".join(self.recent))

    def run_autonomy(self):
        self.assertTrue(self.start().success)
        self.wait_for(lambda: self.state.mode == AutonomyState.RUNNING, "autonomy running", 5)

    # --- scenarios
    def scenario_arena(self):
        duration = rospy.get_param("~duration", 300.0)
        self.run_autonomy()
        t0 = self.now()
        next_report = t0
        answered = set()
        helped = []  # sim times the operator answered a help request by restarting the autonomy
        max_help = rospy.get_param("~max_help", 2)
        while self.now() - t0 < duration:
            self.assert_safe()
            self.answer_victims(answered)
            self.answer_help(helped, max_help, t0)
            if self.now() >= next_report:
                rospy.loginfo("arena: %.0f s, at (%.2f, %.2f), %.1f m driven, %s", self.now() - t0,
                              *self.position(), self.path_length, self.winners)
                next_report += 30.0
            self.sim_sleep(1.0)
        rospy.loginfo("arena: %.1f m driven; victims answered: %s; help requests answered: %d; cycles won: %s",
                      self.path_length, sorted(answered), len(helped), self.winners)
        self.assertGreater(self.path_length, 15.0, "the robot explored, it did not stand about")
        self.assertGreater(self.winners.get("motion_planner", 0), 0)
        self.assertGreater(self.winners.get("obstacle_avoidance", 0), 0)
        # A victim found in the last seconds waits for its answer (Victim Found is not interruptible)
        # before stop and teleop are tried on a driving robot.
        end = self.now() + 30.0
        while self.now() < end and not self.driving():
            self.answer_victims(answered)
            self.answer_help(helped, max_help, t0)
            self.sim_sleep(0.5)
        self.check_stop_and_teleop()

    def answer_help(self, helped, max_help, t0):
        """Back Off gave up and asked for help: the robot stands still, which is safe, and the
        operator restarts it, as the paper's operator would. Only a few such answers are allowed:
        a robot that needs the operator all the time is not autonomous."""
        with self.lock:
            stopped, message = self.state.mode == AutonomyState.STOPPED, self.state.message
        if not stopped:
            return
        self.assertIn("needs the operator", message, "autonomy stopped: " + message)
        helped.append(self.now())
        with self.lock:
            recent = "\n".join(self.recent)
        rospy.loginfo("arena: the operator restarts the autonomy at %.1f s: %s\nthe last cycles:\n%s",
                      self.now() - t0, message, recent)
        self.assertLessEqual(len(helped), max_help, "autonomy asked for help %d times: %s\nthe last cycles:\n%s"
                             % (len(helped), message, recent))
        self.run_autonomy()

    def driving(self):
        with self.lock:
            return self._driving_locked()

    def _driving_locked(self):
        """Whether the last command moves a track; the caller holds self.lock (wait_for does)."""
        return bool(self.cmds) and abs(self.cmds[-1][1].left) + abs(self.cmds[-1][1].right) > 0.05

    def answer_victims(self, answered):
        """The operator's answer while Victim Found waits: he looks at the pictures and confirms."""
        with self.lock:
            pending = [v.id for v in self.victims if v.state == Victim.PENDING and v.id not in answered]
            waiting = self.trace is not None and self.trace.winner == "victim_found"
        if not (pending and waiting):
            return
        self.sim_sleep(3.0)
        confirm = rospy.ServiceProxy("victims/confirm", ConfirmVictim)
        for vid in pending:
            confirm(id=vid, accept=True)
            answered.add(vid)

    def check_stop_and_teleop(self):
        cycle = 0.1  # [s] one autonomy cycle at the Situation's 10 Hz
        # Stop: the zero command is out before the service returns; nothing else follows.
        self.wait_for(self._driving_locked, "the autonomy driving", 30)
        t_stop = self.now()
        self.assertTrue(self.stop().success)
        t_stopped = self.now()
        self.wait_for(lambda: self.cmds[-1][0] >= t_stop and self.cmds[-1][1].left == 0.0, "a zero command", cycle + 0.05)
        self.wait_for(lambda: self.state.mode == AutonomyState.STOPPED, "mode STOPPED", cycle + 0.05)
        self.sim_sleep(1.0)
        # Judged by order (one connection keeps it), not by arrival time alone: the nodelet runs the
        # stop and its cycles one at a time, but a cycle's drive command sent before the stop reached
        # it once came in here 0.1 sim-s after t_stop (the service call and this node's callbacks lag
        # on two busy cores). So: nothing drives after the stop's zero (the last command is a zero),
        # and a stopped autonomy sends nothing at all once what it sent before the stop is in.
        with self.lock:
            after = [(t - t_stop, c) for t, c in self.cmds if t >= t_stop]
        shown = ", ".join("(%.3f, %.2f, %.2f)" % (t, c.left, c.right) for t, c in after[-8:])
        self.assertFalse(after[-1][1].left != 0.0 or after[-1][1].right != 0.0,
                         "a stopped autonomy sent commands: after the stop (s, left, right) " + shown)
        self.assertLess(after[-1][0], t_stopped - t_stop + 0.5,
                        "a stopped autonomy sent commands 0.5 s after the stop: (s, left, right) " + shown)
        # Teleop: takes over at once, autonomy does not come back by itself.
        self.run_autonomy()
        self.wait_for(lambda: self.trace.winner != "" and self.cmds[-1][0] > self.now() - 0.2, "autonomy commands", 10)
        teleop = TrackCommand(left=-0.12, right=0.12)
        t_teleop = self.now()
        stop_feed = threading.Event()

        def feed():
            while not stop_feed.is_set() and not rospy.is_shutdown():
                teleop.header.stamp = rospy.Time.now()
                self.teleop_pub.publish(teleop)
                time.sleep(0.02)
        feeder = threading.Thread(target=feed)
        feeder.start()
        try:
            # The command and a TELEOP state go out at once. Passing runs took 0.11 s while the state
            # waited for the next cycle, and a fresh-clone CI once took over 0.15 s (the first
            # message's way through ROS on two busy cores): two cycles.
            self.wait_for(lambda: self.state.mode == AutonomyState.TELEOP and self.cmds[-1][1].left == -0.12,
                          "teleop taking over", 2 * cycle + 0.05)
            t_took = self.now()
            self.sim_sleep(2.0)
            with self.lock:
                others = [c for t, c in self.cmds if t > t_took + 0.01 and c.left != -0.12]
                mode = self.state.mode
            self.assertEqual(others, [], "autonomy commands while the operator drives")
            self.assertEqual(mode, AutonomyState.TELEOP)
            rospy.loginfo("teleop took over %.3f s (sim) after its first command", t_took - t_teleop)
        finally:
            stop_feed.set()
            feeder.join()

    def scenario_dead_end(self):
        self.run_autonomy()
        # Out of the corridor's open end (x = -1.5), facing away from the closed one. Eq. (2)-(3)
        # facing the end wall with both sides free command zero; sensor noise sometimes tips them
        # into a turn that gets the robot out alone, and otherwise the robot stands, Stuck is
        # raised, and Back Off must take over. Either way out, but never stuck without Back Off.
        stuck = [None]

        def out():
            if stuck[0] is None and self.trace is not None and "stuck" in self.trace.flags_set:
                stuck[0] = self.now()
            return self.position()[0] < -1.7 or bool(self.events)
        self.wait_for(out, "the robot out of the dead end", 150)
        self.assert_safe()
        rospy.loginfo("dead end: out after %.1f m; Stuck raised %s; cycles won: %s", self.path_length,
                      "at %.1f s" % stuck[0] if stuck[0] is not None else "never", self.winners)
        if stuck[0] is not None:
            self.assertGreater(self.winners.get("back_off", 0), 0, "Stuck was raised and Back Off never won")
        else:
            self.assertGreater(self.winners.get("obstacle_avoidance", 0), 0)

    def scenario_ditch(self):
        self.run_autonomy()
        t0 = self.now()
        saw_ditch = [False]

        def watch():
            saw_ditch[0] |= self.trace is not None and "ditch" in self.trace.flags_set
            return self.now() - t0 > 60.0 or bool(self.events)
        self.wait_for(watch, "60 sim seconds", 70)
        self.assert_safe()
        rospy.loginfo("ditch: %.1f m driven; cycles won: %s; state %d %s", self.path_length, self.winners,
                      self.state.mode, self.state.message)
        self.assertTrue(saw_ditch[0], "Ditch was raised")
        self.assertGreater(self.winners.get("back_off", 0), 0)
        x, y = self.position()
        self.assertTrue(-3.4 < x < 0.6 and abs(y) < 1.5, "still on the deck: (%.2f, %.2f)" % (x, y))

    def scenario_ramp(self):
        """Two rooms joined only by a ramp passage (x = 0: up 0.2 m at 15 deg, a 0.6 m plateau,
        down again to its foot at x = 1.05): the frontiers beyond take the robot up, over the
        crest and down, without a fall, a collision or the operator."""
        self.run_autonomy()
        deadline = rospy.get_param("~deadline", 150.0)
        furthest = [-10.0]
        lines = []

        def beyond():
            x = self.position()[0]
            if x > furthest[0] + 0.1 or (x > -0.8 and len(lines) < 400 and self.recent):
                lines.append(self.recent[-1])
            furthest[0] = max(furthest[0], x)
            # Past the foot and level on the floor (the east room ends at a wall stub at x = 1.9).
            q = self.truth.pose.pose.orientation
            level = abs(math.asin(max(-1.0, min(1.0, 2 * (q.w * q.y - q.z * q.x))))) < 0.05
            return (x > 1.2 and self.truth.pose.pose.position.z < 0.02 and level) or bool(self.events) or \
                self.state.mode == AutonomyState.STOPPED
        reached = wait_until(beyond, deadline, 4.0 * deadline + 30.0, lock=self.lock, poll=0.05)
        with self.lock:
            seen = "cycles won %s; on and near the ramp:\n%s" % (self.winners, "\n".join(lines[-150:]))
            self.assertEqual(self.events, [], "the simulator saw: " + "; ".join(self.events) + "\n" + seen)
        if not reached:
            self.fail("the robot got no further than x = %.2f in %.0f sim s; %s" % (furthest[0], deadline, seen))
        self.assertNotEqual(self.state.mode, AutonomyState.STOPPED, "autonomy stopped at x = %.2f (furthest %.2f): %s; %s"
                            % (self.position()[0], furthest[0], self.state.message, seen))
        rospy.loginfo("ramp: beyond its foot after %.1f m; cycles won: %s", self.path_length, self.winners)

    def scenario_victim(self):
        self.run_autonomy()
        self.wait_for(lambda: self.trace.winner == "victim_found", "Victim Found", 60)
        pending = [None]

        def a_pending_victim():
            pending[0] = next((v for v in self.victims if v.state == Victim.PENDING), None)
            return pending[0] is not None
        self.wait_for(a_pending_victim, "a pending victim", 10)
        # It stands still while the victim waits for the operator.
        t_found = self.now()
        start_xy = self.position()
        self.sim_sleep(8.0)
        with self.lock:
            self.assertEqual(self.trace.winner, "victim_found")
            moved = math.hypot(self.position()[0] - start_xy[0], self.position()[1] - start_xy[1])
            late = [c for t, c in self.cmds if t > t_found + 0.5 and (c.left != 0.0 or c.right != 0.0)]
        self.assertLess(moved, 0.05)
        self.assertEqual(late, [], "commands while waiting for the operator")
        rospy.wait_for_service("victims/confirm", 10)
        answer = rospy.ServiceProxy("victims/confirm", ConfirmVictim)(id=pending[0].id, accept=True)
        self.assertTrue(answer.success, answer.message)
        # Confirmed: the flags clear and the robot drives on.
        self.wait_for(lambda: self.trace.winner not in ("", "victim_found") and
                      abs(self.cmds[-1][1].left) + abs(self.cmds[-1][1].right) > 0.05, "driving on", 10)
        self.assert_safe()

    def test_scenario(self):
        getattr(self, "scenario_" + rospy.get_param("~scenario"))()


if __name__ == "__main__":
    rospy.init_node("autonomy_sim_check")
    rostest.rosrun("rugbot_autonomy", "autonomy_sim_" + rospy.get_param("~scenario", "x"), Scenario)

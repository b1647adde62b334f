"""A timed autonomous mission on a running stack: the headless operator and the recorder.

The operator starts the autonomy, answers victims as the paper's operator would (looks a few
seconds, then confirms), restarts the autonomy when a behaviour asks for help, and at the end
stops it, saves the maps, renders the screenshots and writes the scorecard. Every wait is on sim
time with a wall-clock bound; nothing sleeps for a result."""
import math
import os
import subprocess
import sys
import threading
import time

import rospkg
import rospy
import tf2_ros
from nav_msgs.msg import OccupancyGrid, Odometry
from rugbot_msgs.msg import AutonomyState, AutonomyTrace, SimEvent, SimVictimArray, Victim, VictimArray
from rugbot_msgs.srv import ConfirmVictim, SaveMap
from std_srvs.srv import Trigger

from rugbot_mission import scorecard, world_geometry
from rugbot_mission.coverage import MapGrid, ReachableArea
from rugbot_mission.scorecard import MissionLog, Pose2D
from rugbot_mission.waiting import wait_until

EVENT_KINDS = {SimEvent.COLLISION: "collision", SimEvent.FALL: "fall", SimEvent.TIP_OVER: "tip-over"}
_PRINT_LOCK = threading.Lock()
STATE_NAMES = {Victim.PENDING: "pending", Victim.CONFIRMED: "confirmed", Victim.DISCARDED: "discarded"}


def yaw_of(q):
    return math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))


def pose_of(msg):
    p = msg.pose.pose
    return Pose2D(p.position.x, p.position.y, yaw_of(p.orientation))


class MissionError(RuntimeError):
    pass


class Mission:
    """Parameters (private): out (folder), world (SDF file, for the reachable area), duration [sim
    s], progress_period [sim s], screenshot_period [sim s, 0: the final one only], rviz_config,
    look_time [sim s the operator looks at a victim before answering], end_early (stop once every
    true victim is found and coverage reaches `target_coverage`), max_help (restarts after help
    requests before the mission gives up; -1: no limit).

    `robot` names one robot of several (its namespace, "robot1"): its topics, services and map
    frame are under it, its mission folder is out/<robot>, and the simulator's victims list stays
    shared."""

    def __init__(self, robot=""):
        g = rospy.get_param
        self.robot = robot
        self.ns = robot + "/" if robot else ""
        if not rospy.has_param("~world"):
            raise MissionError("~world: the SDF world the simulator runs is needed for the reachable area")
        self.out = os.path.abspath(os.path.join(g("~out", "mission"), robot))
        self.world = g("~world")
        self.duration = float(g("~duration", 600.0))
        self.progress_period = float(g("~progress_period", 15.0))
        self.screenshot_period = float(g("~screenshot_period", 120.0))
        self.rviz_config = g("~rviz_config", "")
        self.look_time = float(g("~look_time", 3.0))
        self.end_early = bool(g("~end_early", False))
        self.target_coverage = float(g("~target_coverage", 0.8))
        self.max_help = int(g("~max_help", -1))
        self.robot_radius = float(g("~robot_radius", 0.33))
        self.silence_limit = float(g("~silence_limit", 10.0))  # [sim s] without autonomy/trace ends the mission
        if not os.path.isfile(self.world):
            raise MissionError("~world: no such file: %s" % self.world)
        if not self.duration > 0 or not self.progress_period > 0 or self.screenshot_period < 0 or not self.silence_limit > 0:
            raise MissionError("~duration, ~progress_period and ~silence_limit must be > 0, ~screenshot_period >= 0")
        os.makedirs(os.path.join(self.out, "screenshots"), exist_ok=True)
        self.lock = threading.Lock()
        self.truth = self.state = self.trace = self.map_msg = self.sim_victims = self.victims = None
        self.log = None
        # Whether the callbacks add to the log: from the start to the end of the mission, not while
        # finish() writes it out (a path still growing then had failed its plot: x and y of two lengths).
        self.recording = False
        self._prev_trace = None
        self._shot = None  # the screenshot running in the background: (thread, path)
        self.shots = []
        self.shot_displays = "RobotModel,Map"  # the rviz displays a screenshot waits for
        self.tf = tf2_ros.Buffer(rospy.Duration(30.0))
        self.tf_listener = tf2_ros.TransformListener(self.tf)
        self.subs = [
            rospy.Subscriber(self.ns + "sim/ground_truth", Odometry, self._on_truth, queue_size=50),
            rospy.Subscriber(self.ns + "sim/events", SimEvent, self._on_event, queue_size=50),
            rospy.Subscriber("sim/victims", SimVictimArray, self._keep("sim_victims")),
            rospy.Subscriber(self.ns + "autonomy/state", AutonomyState, self._keep("state")),
            rospy.Subscriber(self.ns + "autonomy/trace", AutonomyTrace, self._on_trace, queue_size=50),
            rospy.Subscriber(self.ns + "victims", VictimArray, self._keep("victims")),
            rospy.Subscriber(self.ns + "map", OccupancyGrid, self._keep("map_msg")),
        ]

    # --- subscriptions (under the lock)
    def _keep(self, name):
        def cb(msg):
            with self.lock:
                setattr(self, name, msg)
        return cb

    def _on_truth(self, m):
        with self.lock:
            self.truth = m
            if self.recording:
                p = m.pose.pose.position
                t = m.header.stamp.to_sec()
                if not self.log.path or t - self.log.path[-1][0] >= 0.1:
                    self.log.path.append((t, p.x, p.y))

    def _on_event(self, m):
        with self.lock:
            if self.recording:
                p = self.truth.pose.pose.position if self.truth else None
                self.log.events.append((m.header.stamp.to_sec(), EVENT_KINDS.get(m.type, "event %d" % m.type), m.what,
                                        p.x if p else float("nan"), p.y if p else float("nan"), float(m.height)))

    def _on_trace(self, m):
        with self.lock:
            self.trace = m
            t = m.header.stamp.to_sec()
            if self.recording and self._prev_trace is not None and m.mode != AutonomyState.STOPPED:
                dt = min(max(t - self._prev_trace, 0.0), 0.5)
                name = m.winner or "(stopped)"
                self.log.behaviour_time[name] = self.log.behaviour_time.get(name, 0.0) + dt
                if "stuck" in m.flags_set:
                    self.log.stuck_time += dt
            self._prev_trace = t

    # --- helpers
    def now(self):
        return rospy.Time.now().to_sec()

    def wait_for(self, condition, what, sim_timeout, wall_timeout=None):
        wall = wall_timeout if wall_timeout is not None else 4.0 * sim_timeout + 60.0
        if not wait_until(condition, sim_timeout, wall, lock=self.lock):
            raise MissionError("timed out waiting for " + what)

    def progress(self, text):
        # One write per line, under a lock: a team's missions print from their own threads, and
        # print() writes the text and its newline apart.
        with _PRINT_LOCK:
            sys.stdout.write("mission%s: %s\n" % (" " + self.robot if self.robot else "", text))
            sys.stdout.flush()

    def world_from_map_now(self):
        """Where the map frame lies in the world: the true pose times the inverse of the map's pose
        of the robot, both now (at the start, before the robot moves)."""
        truth = pose_of(self.truth)
        try:
            map_base = self.to_map(self.truth.child_frame_id or self.ns + "base_link", timeout=5.0)
        except tf2_ros.TransformException as e:
            raise MissionError("no tf map -> base_link to place the map in the world: %s" % e)
        return truth.compose(map_base.inverse())

    def to_map(self, frame, timeout=2.0):
        """The 2D transform map <- frame (latest)."""
        if frame in ("", self.ns + "map"):
            return Pose2D()
        tr = self.tf.lookup_transform(self.ns + "map", frame, rospy.Time(0), rospy.Duration(timeout)).transform
        return Pose2D(tr.translation.x, tr.translation.y, yaw_of(tr.rotation))

    def reports(self):
        """[(id, state, map x, map y)] of the tracked victims now."""
        with self.lock:
            msg = self.victims
        if msg is None:
            return []
        try:
            to_map = self.to_map(msg.header.frame_id)
        except tf2_ros.TransformException as e:
            rospy.logwarn("mission: victims in %s not placed on the map (%s); taken as map", msg.header.frame_id, e)
            to_map = Pose2D()
        out = []
        for v in msg.victims:
            x, y = to_map.apply(v.position.x, v.position.y)
            out.append((v.id, STATE_NAMES.get(v.state, "?"), float(x), float(y)))
        return out

    def sample_coverage(self):
        with self.lock:
            msg = self.map_msg
        if msg is None:
            return 0.0
        c = self.reachable.covered(MapGrid.from_msg(msg), self.log.world_from_map.apply)
        self.log.coverage.append((self.now(), c))
        return c

    def final_seen(self):
        """The reachable raster's cells this robot's last map marks free (for a team's union)."""
        with self.lock:
            msg = self.map_msg
        if msg is None:
            return self.reachable.seen(MapGrid([-1], 1, 1, 1.0, (0.0, 0.0)), self.log.world_from_map.apply)
        return self.reachable.seen(MapGrid.from_msg(msg), self.log.world_from_map.apply)

    def found(self):
        card = scorecard.compute(self._log_with_reports())
        return card["victims"]["found"]

    def _log_with_reports(self):
        self.log.reports = self.reports()
        return self.log

    def screenshot(self, name, block=False):
        """Renders rviz off-screen into screenshots/NAME.png, in the background unless `block`;
        skipped while the last one is still rendering."""
        if not self.rviz_config:
            return
        if self._shot is not None and self._shot[0].is_alive():
            if not block:
                return
            self._shot[0].join()
        tool = os.path.join(rospkg.RosPack().get_path("rugbot_operator"), "scripts", "rviz_screenshot")
        path = os.path.join(self.out, "screenshots", name + ".png")

        def render():
            r = subprocess.run(["/usr/bin/python3", tool, "--config", self.rviz_config, "--output", path,
                                "--wait-for", self.shot_displays, "--timeout", "90"],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            if r.returncode == 0 and os.path.exists(path):
                self.shots.append(path)
            else:
                rospy.logwarn("mission: screenshot %s failed: %s", name, r.stdout.strip()[-300:])
        th = threading.Thread(target=render, daemon=True)
        th.start()
        self._shot = (th, path)
        if block:
            th.join()

    # --- the mission
    def run(self):
        self.wait_for(lambda: self.truth is not None and self.state is not None and self.sim_victims is not None,
                      "the simulator's ground truth and victims, and autonomy/state", 120)
        self.wait_for(lambda: self.map_msg is not None, "the first map", 30)
        start = pose_of(self.truth)
        self.reachable = ReachableArea(self.world, (start.x, start.y), radius=self.robot_radius)
        log = MissionLog(os.path.basename(self.world), start, self.duration)
        log.world_from_map = self.world_from_map_now()
        log.reachable_area = self.reachable.area()
        log.truth_victims = [(v.id, v.name, v.position.x, v.position.y) for v in self.sim_victims.victims]
        log.unreachable = {name for _, name, x, y in log.truth_victims if not self.reachable.reaches(x, y)}
        log.decoys = world_geometry.heat_sources(self.world)
        log.driven_on = world_geometry.driven_on(self.world)
        rospy.wait_for_service(self.ns + "autonomy/start", 60)
        start_srv = rospy.ServiceProxy(self.ns + "autonomy/start", Trigger)
        stop_srv = rospy.ServiceProxy(self.ns + "autonomy/stop", Trigger)
        confirm = rospy.ServiceProxy(self.ns + "victims/confirm", ConfirmVictim)
        with self.lock:
            self.log = log
            self.recording = True
        log.t_start = self.now()
        if not start_srv().success:
            raise MissionError("autonomy/start refused")
        self.wait_for(lambda: self.state.mode != AutonomyState.STOPPED, "the autonomy running", 5)
        self.progress("started in %s at (%.2f, %.2f), %.0f sim s, %d victims to find, %.1f m^2 reachable; folder %s" % (
            log.world, start.x, start.y, self.duration, len(log.truth_victims), log.reachable_area, self.out))
        wall0 = time.time()
        next_progress = next_coverage = log.t_start
        next_shot = log.t_start + self.screenshot_period if self.screenshot_period > 0 else float("inf")
        looked_since = {}
        answered = set()
        coverage = 0.0
        try:
            while not rospy.is_shutdown():
                now = self.now()
                elapsed = now - log.t_start
                if elapsed >= self.duration:
                    log.ended_because = "the mission's %.0f s are up" % self.duration
                    break
                with self.lock:
                    pending = [v.id for v in (self.victims.victims if self.victims else [])
                               if v.state == Victim.PENDING and v.id not in answered]
                    waiting = self.trace is not None and self.trace.winner == "victim_found"
                    mode, message = self.state.mode, self.state.message
                    behaviour = self.trace.winner if self.trace else ""
                    last_trace = self._prev_trace if self._prev_trace is not None else log.t_start
                # The autonomy traces every cycle: silence is a stack that died (the base stops
                # on its own), and a mission that drove on would score a robot standing still.
                if now - last_trace > self.silence_limit:
                    log.ended_because = ("the autonomy went silent: no %sautonomy/trace for %.0f sim s (did its "
                                         "nodelet manager die? see the launch log)" % (self.ns, now - last_trace))
                    self.progress("%s %s" % (self.clock(elapsed), log.ended_because))
                    break
                # The operator looks at the pictures a few seconds, then answers.
                for vid in pending:
                    looked_since.setdefault(vid, now)
                    if waiting and now - looked_since[vid] >= self.look_time:
                        r = confirm(id=vid, accept=True)
                        log.answers.append((now, vid, True))
                        answered.add(vid)
                        if not r.success:
                            rospy.logwarn("mission: confirming victim %d: %s", vid, r.message)
                if mode == AutonomyState.STOPPED:
                    log.interventions.append((now, "restarted the autonomy: " + (message or "stopped")))
                    self.progress("%s the autonomy stopped (%s); the operator restarts it" % (self.clock(elapsed), message))
                    if 0 <= self.max_help < len(log.interventions):
                        log.ended_because = "the autonomy needed the operator %d times" % len(log.interventions)
                        break
                    start_srv()
                    self.wait_for(lambda: self.state.mode != AutonomyState.STOPPED, "the autonomy restarting", 5)
                if now >= next_coverage:
                    coverage = self.sample_coverage()
                    next_coverage += 5.0
                if now >= next_shot:
                    self.screenshot("t%04d" % int(round(elapsed)))
                    next_shot += self.screenshot_period
                if now >= next_progress:
                    found = self.found()
                    self.progress("%s sim, coverage %3.0f %%, victims %d/%d, %-18s %.1f m driven, %.1fx real time" % (
                        self.clock(elapsed), 100 * coverage, found, len(log.truth_victims), behaviour or "-",
                        scorecard.path_length(log.path), elapsed / max(time.time() - wall0, 1e-3)))
                    next_progress += self.progress_period
                    if self.end_early and found == len(log.truth_victims) and coverage >= self.target_coverage:
                        log.ended_because = "every victim found and %.0f %% covered" % (100 * coverage)
                        break
                time.sleep(0.05)
        finally:
            log.t_end = self.now()
            try:
                stop_srv()
            except rospy.ServiceException as e:
                rospy.logwarn("mission: autonomy/stop: %s", e)
        if rospy.is_shutdown():
            raise MissionError("ROS shut down during the mission")
        self.sample_coverage()
        return self.finish()

    @staticmethod
    def clock(seconds):
        return "%02d:%02d" % (int(seconds) // 60, int(seconds) % 60)

    def finish(self):
        """Saves the maps, the last screenshot and the scorecard into the mission folder."""
        with self.lock:
            self.recording = False
        log = self._log_with_reports()
        for srv, path in ((self.ns + "slam/save", self.out), (self.ns + "octomap/save", os.path.join(self.out, "octomap.bt"))):
            try:
                rospy.wait_for_service(srv, 10)
                r = rospy.ServiceProxy(srv, SaveMap)(path=path)
                if not r.success:
                    rospy.logwarn("mission: %s: %s", srv, r.message)
            except (rospy.ServiceException, rospy.ROSException) as e:
                rospy.logwarn("mission: %s: %s", srv, e)
        self.screenshot("final", block=True)
        card = scorecard.compute(log)
        card["screenshots"] = sorted(os.path.relpath(p, self.out) for p in self.shots)
        scorecard.write_yaml(card, os.path.join(self.out, "scorecard.yaml"))
        scorecard.plot(card, os.path.join(self.out, "scorecard.png"))
        with self.lock:
            grid = MapGrid.from_msg(self.map_msg) if self.map_msg else None
        r = self.reachable
        bounds = (r.origin[0], r.origin[0] + r.mask.shape[1] * r.resolution, r.origin[1], r.origin[1] + r.mask.shape[0] * r.resolution)
        scorecard.plot_map(grid, log, card, os.path.join(self.out, "map.png"), bounds)
        print(scorecard.summary(card), flush=True)
        self.progress("folder %s: map.pgm/.yaml, map.png, octomap.bt, victims/, screenshots/, scorecard.yaml/.png" % self.out)
        return card

"""A mission of several robots under one operator: each robot runs its own Mission (its
namespace, its folder out/<robot>), at once, and the team's scorecard adds up the merged victims
list (victim_merger, world frame) and the union of the robots' maps."""
import os
import threading

import rospy
from rugbot_msgs.msg import VictimArray

from rugbot_mission import scorecard
from rugbot_mission.mission import STATE_NAMES, Mission, MissionError


class TeamMission:
    """Parameters: those of Mission (shared), plus ~robots (their namespaces). The rviz config
    (~rviz_config) is the team's: one picture of all robots at the end."""

    def __init__(self, robots):
        if len(robots) < 2 or len(set(robots)) != len(robots):
            raise MissionError("~robots: two or more distinct namespaces, got %s" % robots)
        self.robots = list(robots)
        self.missions = [Mission(r) for r in self.robots]
        self.rviz_config = rospy.get_param("~rviz_config", "")
        self.out = os.path.abspath(rospy.get_param("~out", "mission"))
        for m in self.missions:
            m.rviz_config = ""  # the team takes the picture
        self.merged = None
        self.lock = threading.Lock()
        self.sub = rospy.Subscriber("victims", VictimArray, self._on_merged)

    def _on_merged(self, msg):
        with self.lock:
            self.merged = msg

    def run(self):
        cards, errors = {}, {}

        def one(m):
            try:
                cards[m.robot] = m.run()
            except Exception as e:  # reported below, with the robot's name
                errors[m.robot] = e
        threads = [threading.Thread(target=one, args=(m,), daemon=True) for m in self.missions]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        if errors:
            raise MissionError("; ".join("%s: %s" % (r, e) for r, e in sorted(errors.items())))
        return self.finish(cards)

    def finish(self, cards):
        with self.lock:
            msg = self.merged
        if msg is not None and msg.header.frame_id not in ("world", "/world"):
            raise MissionError("the merged victims are in %s, not world" % msg.header.frame_id)
        merged = [(v.id, STATE_NAMES.get(v.state, "?"), v.position.x, v.position.y) for v in (msg.victims if msg else [])]
        first = self.missions[0]
        seen = {m.robot: m.final_seen() for m in self.missions}
        union_mask = first.reachable.mask.copy()
        for m in self.missions[1:]:
            union_mask |= m.reachable.mask
        union_seen = None
        for s in seen.values():
            union_seen = s if union_seen is None else union_seen | s
        team_coverage = float((union_seen & union_mask).sum()) / max(int(union_mask.sum()), 1)
        card = scorecard.team_compute(cards, merged, first.log.truth_victims, team_coverage,
                                      {r: m.reachable.share(seen[r]) for r, m in zip(self.robots, self.missions)})
        if self.rviz_config:
            first.rviz_config, first.out = self.rviz_config, self.out
            first.shot_displays = "Map team"  # as rviz/two_robots.rviz names it
            os.makedirs(os.path.join(self.out, "screenshots"), exist_ok=True)
            first.screenshot("team", block=True)
            card["screenshots"] = ["screenshots/team.png"] if first.shots else []
        scorecard.write_yaml(card, os.path.join(self.out, "scorecard.yaml"))
        print(scorecard.team_summary(card), flush=True)
        print("mission: folder %s: scorecard.yaml, screenshots/, and one folder per robot (%s)" % (
            self.out, ", ".join(self.robots)), flush=True)
        return card

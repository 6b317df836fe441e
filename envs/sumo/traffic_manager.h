#pragma once
/// The NPC traffic of an episode around the ego (libsumo; only in the simulator process):
/// placement near the route, insertion into SUMO, what SUMO reports about them every step, and
/// their removal and replacement (far from the ego, not inserted in time, jammed, collided with
/// each other, arrived). envs/navigation_env.h describes the traffic as the caller sees it.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "envs/env_types.h"
#include "envs/road_network.h"
#include "envs/sumo/sim_util.h"
#include "gin/options/env.h"

namespace gin::envs {

/// One NPC as the environment keeps it.
struct Npc {
  std::string sumo_id;
  std::int64_t id = -1;
  double length = 5.0;
  double width = 1.8;
  double added_time = 0.0;
  bool inserted = false;
  bool managed = true;  ///< removed and re-inserted by the traffic manager
  bool hold = false;
  bool have_prev = false;
  bool collided = false;       ///< with another NPC (SUMO's list): removed and replaced
  bool yielding = false;       ///< paper traffic: its speed is held down for the ego
  bool lane_locked = false;    ///< paper traffic: no lane changes while beside the ego
  double release_time = -1.0;  ///< s: a held staged NPC drives from then on (< 0: never)
  int extended_at = -1;        ///< route index at which its route was last extended
  Vec2 anchor;                 ///< where it was at anchor_time (jam detection)
  double anchor_time = -1.0;   ///< s; -1: not yet set
  AgentState state;            ///< latest, centre based
};

class TrafficManager {
 public:
  /// `network` and `rng` (the episode's random source, shared with the route draw so that an
  /// episode is one random sequence) must outlive the manager.
  TrafficManager(const EnvOptions& options, const RoadNetwork& network, Rng& rng);

  /// A new episode in a freshly loaded simulation: forgets every NPC, keeps candidate spawn
  /// points within env.npc_route_distance of `route` (and of its bounds `region`), keeps
  /// env.npc_count random NPCs when `random_npcs`.
  void begin_episode(const Polyline& route, const Bounds& region, double npc_length,
                     double npc_width, bool random_npcs);
  /// Inserts a hand-placed NPC. Throws gin::DataError for an unknown lane; SUMO's errors pass.
  void add_staged(const NpcSpec& spec);
  /// Places the random NPCs of the episode start, at least env.npc_start_clearance from `ego`.
  void fill_at_reset(Vec2 ego);
  /// After the first step: NPCs SUMO could not insert at once are dropped (later ones enter
  /// far from the ego).
  void drop_uninserted();
  /// After every SUMO step: departures, arrivals, teleports, then every NPC's state.
  void read(double time);
  /// Before every SUMO step, with the ego already moved: held staged NPCs whose time has come
  /// drive off; with paper traffic, every NPC whose path ahead meets the ego's predicted box
  /// within a few seconds is slowed to stop short of it (and let go once it does not), and
  /// random NPCs next to the ego do not change lanes.
  void before_step(const AgentState& ego, double time);
  /// SUMO's collision list of the last step: NPCs that hit each other are marked for
  /// replacement (npc_collisions() counts them); returns the id of the NPC in a collision with
  /// `ego_id`, -1 if none.
  std::int64_t read_collisions(const std::string& ego_id);
  /// Collisions between NPCs in the last step's list.
  int npc_collisions() const { return npc_collisions_; }
  /// Removes NPCs farther than env.npc_radius from `ego`, not inserted in time, jammed or
  /// collided, then inserts new ones at least env.npc_min_spawn_distance from the ego.
  void manage(Vec2 ego, double time);

  const std::vector<Npc>& npcs() const { return npcs_; }  ///< sorted by id
  int live_count() const;
  std::vector<AgentState> states() const;  ///< inserted NPCs, sorted by id

 private:
  struct SpawnPoint {
    int lane = -1;     // into RoadNetwork::lanes()
    double pos = 0.0;  // m along the lane
    Vec2 xy;
    double heading = 0.0;  // rad, lane direction there
  };

  /// A new NPC at `at`: the next id, its SUMO id, the configured size.
  Npc new_npc(Vec2 at);
  /// Inserts `npc` into SUMO now, on lane `lane_index` of the first edge of `route` at `pos` m,
  /// with SUMO's departure speed `speed` ("max" or m/s).
  void add_to_sumo(const Npc& npc, const std::vector<std::string>& route, int lane_index,
                   double pos, const std::string& speed);
  bool spawn(Vec2 ego, double min_distance, double time);
  bool spawn_point_clear(const SpawnPoint& sp, Vec2 ego) const;
  std::vector<std::string> random_route(int from_edge);
  void top_up(Vec2 ego, double min_distance, double time, int max_failures);
  /// The centre line an NPC will drive, from its centre, at least `length` m long: its lane
  /// from where it is, then the lanes its route takes through the junctions ahead (SUMO's
  /// connections, internal lanes included); straight on along its last direction where the
  /// route leaves its lane (a lane change) or ends.
  Polyline path_ahead(const Npc& npc, double length) const;
  /// Paper traffic: whether the NPC's box, moved along its path ahead, meets the ego's box
  /// within the look-ahead; `stop_distance` is how far it may still drive.
  bool path_meets_ego(const Npc& npc, const AgentState& ego, double* stop_distance) const;
  /// Paper traffic: NPCs near the ego on the last edge of their route get a new destination,
  /// so that none arrives (vanishes) in front of the ego.
  void extend_routes(Vec2 ego);
  /// Whether an NPC is within the sensor range ahead of the ego (not removed for jamming).
  bool in_front_of_ego(const Npc& npc, Vec2 ego) const;
  void read_events();
  void read_states(double time);
  void erase_marked();  // NPCs whose sumo_id was cleared
  void rebuild_index();

  EnvOptions options_;
  const RoadNetwork& network_;
  Rng& rng_;
  std::vector<SpawnPoint> all_spawn_points_;
  std::vector<SpawnPoint> episode_spawn_points_;
  std::vector<int> destination_edges_;  // drivable edges
  std::vector<int> internal_next_;      // per lane: an internal lane's successor, else -1
  std::vector<Npc> npcs_;
  std::unordered_map<std::string, std::size_t> index_;  // sumo id -> position in npcs_
  std::int64_t next_id_ = 1;
  bool random_npcs_ = true;
  int npc_collisions_ = 0;
  Vec2 ego_heading_{1.0, 0.0};  // the ego's heading at the last before_step
  double npc_length_ = 5.0;
  double npc_width_ = 1.8;
};

}  // namespace gin::envs

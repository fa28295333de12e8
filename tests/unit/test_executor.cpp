#include <gtest/gtest.h>

#include "../support/test_support.hpp"

using namespace ladderflow;
using ladderflow::test::run_yaml;

TEST(Executor, RunsAChainOfRealPlugins) {
  const auto run = run_yaml(R"(nodes:
  - id: source
    type: testing.synthetic_cloud
    params: {shape: box, count: 20000, size_m: [1, 1, 1], seed: 3}
  - id: crop
    type: filters.crop_box
    params: {center_m: [0.25, 0, 0], size_m: [0.5, 2, 2]}
  - id: down
    type: filters.voxel_grid
    params: {leaf_m: 0.1}
  - id: sink
    type: testing.cloud_sink
edges:
  - source.out -> crop.in
  - crop.out -> down.in
  - down.out -> sink.in
outputs:
  count: sink.count
  kept: crop.indices
)");
  // The crop keeps x in [0, 0.5]: half the unit box. A 0.1 m grid over a
  // 0.5 x 1 x 1 m block has 5 x 10 x 10 cells, all occupied at this density.
  const auto count = run.output("count").get<std::int64_t>();
  EXPECT_EQ(count, 500);
  const auto& kept = run.output("kept").get<Indices>().values;
  EXPECT_NEAR(static_cast<double>(kept.size()), 10000.0, 300.0);
  EXPECT_EQ(run.result.passes.size(), 1u);
  EXPECT_EQ(run.result.passes[0].runs[1].points_in, 20000u);
  EXPECT_EQ(run.result.passes[0].runs[1].points_out, 2u * kept.size());  // out + indices
}

TEST(Executor, FeedbackEdgeCarriesThePreviousPassValue) {
  const auto run = run_yaml(R"(passes: 3
nodes:
  - id: acc
    type: testing.accumulate
    params: {start: 10, step: 5}
edges:
  - {from: acc.out, to: acc.previous, feedback: true, initial: null}
outputs:
  value: acc.out
  pass: acc.pass
)");
  ASSERT_EQ(run.result.passes.size(), 3u);
  EXPECT_DOUBLE_EQ(run.output("value", 1).get<double>(), 10.0);
  EXPECT_DOUBLE_EQ(run.output("value", 2).get<double>(), 15.0);
  EXPECT_DOUBLE_EQ(run.output("value", 3).get<double>(), 20.0);
  EXPECT_EQ(run.output("pass", 3).get<std::int64_t>(), 3);
}

TEST(Executor, FeedbackFirstPassValueIsDelivered) {
  const auto run = run_yaml(R"(passes: 2
nodes:
  - id: acc
    type: testing.accumulate
    params: {start: 10, step: 1}
edges:
  - {from: acc.out, to: acc.previous, feedback: true, initial: 100}
outputs: {value: acc.out}
)");
  EXPECT_DOUBLE_EQ(run.output("value", 1).get<double>(), 101.0);
  EXPECT_DOUBLE_EQ(run.output("value", 2).get<double>(), 102.0);
}

// The two-step shape of the ladder graphs: pass 2 crops around what pass 1
// found. Pass 1 uses the fallback box (everything); pass 2 a small box
// centred on pass 1's centroid, so it keeps fewer points.
TEST(Executor, SecondPassCropsAroundWhatTheFirstFound) {
  const auto run = run_yaml(R"(passes: 2
nodes:
  - id: source
    type: testing.synthetic_cloud
    params: {shape: box, count: 8000, center_m: [3, 1, 0], size_m: [2, 2, 2], seed: 5}
  - id: roi
    type: geometry.box_from_pose
    params: {size_m: [1, 1, 1], center_in_model_m: [0, 0, 0], fallback_center_m: [0, 0, 0], fallback_size_m: [100, 100, 100]}
  - id: crop
    type: filters.crop_box
  - id: sink
    type: testing.cloud_sink
edges:
  - source.out -> crop.in
  - roi.box -> crop.box
  - crop.out -> sink.in
  - {from: sink.centroid, to: roi.pose, feedback: true, initial: null}
outputs: {count: sink.count, centroid: sink.centroid, box: roi.box}
)");
  EXPECT_EQ(run.output("count", 1).get<std::int64_t>(), 8000);
  const auto& centroid = run.output("centroid", 1).get<Pose>().matrix;
  EXPECT_NEAR(centroid(0, 3), 3.0, 0.05);
  EXPECT_NEAR(centroid(1, 3), 1.0, 0.05);
  const auto& box = run.output("box", 2).get<OrientedBox>();
  EXPECT_NEAR(box.center.x(), 3.0, 0.05);
  EXPECT_NEAR(box.size.x(), 1.0, 1e-12);
  // A 1 m cube at the centre of a 2 m cube holds an eighth of its points.
  EXPECT_NEAR(static_cast<double>(run.output("count", 2).get<std::int64_t>()), 1000.0, 120.0);
}

TEST(Executor, SameResultForEveryThreadCount) {
  const std::string yaml = R"(nodes:
  - {id: a, type: testing.synthetic_cloud, params: {count: 5000, seed: 1}}
  - {id: b, type: testing.synthetic_cloud, params: {count: 5000, seed: 2, shape: sphere}}
  - {id: da, type: filters.voxel_grid, params: {leaf_m: 0.05}}
  - {id: db, type: filters.voxel_grid, params: {leaf_m: 0.05}}
  - {id: sa, type: testing.cloud_sink}
  - {id: sb, type: testing.cloud_sink}
edges: [a.out -> da.in, b.out -> db.in, da.out -> sa.in, db.out -> sb.in]
outputs: {ca: sa.centroid, cb: sb.centroid}
)";
  const auto one = run_yaml(yaml, {}, 1);
  for (int threads : {2, 4}) {
    const auto many = run_yaml(yaml, {}, threads);
    EXPECT_EQ(one.output("ca").get<Pose>().matrix, many.output("ca").get<Pose>().matrix);
    EXPECT_EQ(one.output("cb").get<Pose>().matrix, many.output("cb").get<Pose>().matrix);
  }
}

TEST(Executor, NodeFailureNamesNodeAndPass) {
  try {
    run_yaml(R"(passes: 2
nodes:
  - {id: broken, type: testing.fail, params: {message: sensor unplugged, in_pass: 2}}
)");
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    EXPECT_EQ(std::string(e.what()),
              "inline.yaml: node 'broken' (testing.fail) failed in pass 2: sensor unplugged");
    EXPECT_EQ(e.exit_status(), 1);
  }
}

TEST(Executor, NodesAfterAFailureDoNotRun) {
  try {
    run_yaml(R"(nodes:
  - {id: broken, type: testing.fail}
  - {id: sink, type: testing.cloud_sink}
edges: [broken.out -> sink.in]
)",
             {}, 2);
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("node 'broken'"), std::string::npos);
  }
}

TEST(Executor, LaterPassReusesOutputsOfNodesWhoseInputsAreUnchanged) {
  const auto run = run_yaml(R"(passes: 2
nodes:
  - {id: source, type: testing.synthetic_cloud, params: {count: 100}}
  - {id: sink, type: testing.cloud_sink}
  - {id: acc, type: testing.accumulate}
edges:
  - source.out -> sink.in
  - {from: acc.out, to: acc.previous, feedback: true, initial: null}
outputs: {cloud: sink.cloud}
)");
  const auto& pass2 = run.result.passes[1].runs;
  EXPECT_TRUE(pass2[0].reused);   // no inputs, same parameters: same output
  EXPECT_TRUE(pass2[1].reused);   // its input is the very value of pass 1
  EXPECT_FALSE(pass2[2].reused);  // runs_every_pass(), and its input changed
  EXPECT_EQ(run.output("cloud", 1), run.output("cloud", 2));
}

// `until`: the passes end after the first one whose condition is true; the
// result holds the passes that ran, and the last is the answer. Never true,
// every pass runs.
TEST(Executor, UntilEndsThePassesOnceItsConditionHolds) {
  const auto run_until = [](double threshold) {
    return run_yaml(R"(passes: 5
until: acc.reached
nodes:
  - id: acc
    type: testing.accumulate
    params: {start: 10, step: 5, threshold: "${threshold}"}
edges:
  - {from: acc.out, to: acc.previous, feedback: true, initial: null}
outputs:
  value: acc.out
params: {threshold: 0}
)",
                    {{"threshold", std::to_string(threshold)}});
  };
  const auto early = run_until(20);
  ASSERT_EQ(early.result.passes.size(), 3u);  // 10, 15, 20: true after the third
  EXPECT_DOUBLE_EQ(early.output("value", 3).get<double>(), 20.0);
  const auto never = run_until(1000);
  ASSERT_EQ(never.result.passes.size(), 5u);
  EXPECT_DOUBLE_EQ(never.output("value").get<double>(), 30.0);
}

// check_output_dir on small OUT/ directories built from boxes: it accepts a right plan and
// catches overlaps, wrong keys, colliding disassembly steps and designs that do not interlock.

#include "rif/analysis/geometric_check.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "verify/verify_support.hpp"

namespace rif {
namespace {

using test::box_mm;
using test::um;
using Strings = std::vector<std::string>;

bool has_message(const DesignGeometricReport& d, const std::string& text) {
  for (const std::string& m : d.messages)
    if (m.find(text) != std::string::npos) return true;
  return false;
}

std::vector<std::pair<std::string, std::string>> edges(const DesignGeometricReport& d, Direction dir) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [a, b] : d.blocking[index(dir)]) out.push_back({d.placements[a], d.placements[b]});
  std::sort(out.begin(), out.end());
  return out;
}

TEST(GeometricCheck, AcceptsTheRightLigPlan) {
  const std::string out = test::lig_out().write("verify-lig");
  const GeometricReport r = check_output_dir(out);
  EXPECT_TRUE(r.ok) << to_text(r);
  EXPECT_EQ(r.delta, 2 * 200 + 1 + 1);
  ASSERT_EQ(r.parts.size(), 3u);
  for (const PartMeshReport& p : r.parts) EXPECT_TRUE(p.solid.closed && p.solid.volume_matches) << p.file;
  ASSERT_EQ(r.designs.size(), 1u);
  const DesignGeometricReport& d = r.designs[0];
  EXPECT_EQ(d.placements, (Strings{"K", "A", "B"}));
  EXPECT_TRUE(d.overlaps.empty());
  EXPECT_EQ(d.keys_found, Strings{"K"});
  ASSERT_EQ(d.key_directions.size(), 1u);
  EXPECT_EQ(d.key_directions[0], std::vector<Direction>{Direction::PosZ});
  EXPECT_TRUE(d.keys_match);
  EXPECT_TRUE(d.interlocking);
  EXPECT_TRUE(d.interlocking_with_claimed_keys);
  EXPECT_EQ(d.steps_total, 2u);
  EXPECT_EQ(d.steps_checked, 2u);
  EXPECT_FALSE(d.first_failing_step);
  EXPECT_EQ(d.remaining, Strings{"B"});
  // The joints as the paper models them: K -> A, B everywhere but +z; A -> B everywhere but -x
  // (A's tenon pulls out of B along -x); B -> A everywhere but +x.
  using P = std::pair<std::string, std::string>;
  EXPECT_EQ(edges(d, Direction::PosZ), (std::vector<P>{{"A", "B"}, {"A", "K"}, {"B", "A"}, {"B", "K"}}));
  EXPECT_EQ(edges(d, Direction::NegX), (std::vector<P>{{"A", "K"}, {"B", "A"}, {"B", "K"}, {"K", "A"}, {"K", "B"}}));
  EXPECT_EQ(edges(d, Direction::PosX), (std::vector<P>{{"A", "B"}, {"A", "K"}, {"B", "K"}, {"K", "A"}, {"K", "B"}}));
  EXPECT_EQ(edges(d, Direction::NegZ), (std::vector<P>{{"A", "B"}, {"B", "A"}, {"K", "A"}, {"K", "B"}}));
  const std::string text = to_text(r);
  EXPECT_NE(text.find("verdict: ok"), std::string::npos) << text;
}

TEST(GeometricCheck, AllAsciiAndAllBinaryAgree) {
  const GeometricReport a = check_output_dir(test::lig_out().write("verify-ascii", "ascii"));
  const GeometricReport b = check_output_dir(test::lig_out().write("verify-binary", "binary"));
  EXPECT_TRUE(a.ok);
  EXPECT_TRUE(b.ok);
  for (std::size_t i = 0; i < a.parts.size(); ++i) {
    EXPECT_FALSE(a.parts[i].solid.binary);
    EXPECT_TRUE(b.parts[i].solid.binary);
    EXPECT_EQ(a.parts[i].solid.boxes, b.parts[i].solid.boxes);
  }
}

TEST(GeometricCheck, CatchesAnOverlap) {
  // K's tenon goes into A, which has no mortise for it: a 4 x 4 x 4 mm overlap.
  const GeometricReport r = check_output_dir(test::lig_out({.a_without_mortise = true}).write("verify-overlap"));
  EXPECT_FALSE(r.ok);
  const DesignGeometricReport& d = r.designs[0];
  EXPECT_FALSE(d.ok);
  ASSERT_EQ(d.overlaps.size(), 1u);
  EXPECT_EQ(d.overlaps[0].a, "K");
  EXPECT_EQ(d.overlaps[0].b, "A");
  EXPECT_EQ(d.overlaps[0].volume, static_cast<VolumeUm3>(64) * 1'000'000'000);
  EXPECT_EQ(d.overlaps[0].region, box_mm(3, 3, 6, 7, 7, 10));
  EXPECT_TRUE(has_message(d, "K and A overlap by 64 mm^3"));
  // The text and JSON say so too.
  EXPECT_NE(to_text(r).find("FAILED"), std::string::npos);
  const auto j = to_json(r);
  EXPECT_FALSE(j["ok"].get<bool>());
  EXPECT_DOUBLE_EQ(j["designs"][0]["overlaps"][0]["volume_mm3"].get<double>(), 64.0);
}

TEST(GeometricCheck, CatchesAWrongKeySet) {
  test::OutFixture o = test::lig_out();
  o.design(0)["keys"] = {"A"};
  GeometricReport r = check_output_dir(o.write("verify-keys"));
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.designs[0].keys_match);
  EXPECT_EQ(r.designs[0].keys_found, Strings{"K"});
  EXPECT_EQ(r.designs[0].keys_claimed, Strings{"A"});
  EXPECT_TRUE(r.designs[0].interlocking);  // the design is fine; the claim is not
  EXPECT_FALSE(r.designs[0].interlocking_with_claimed_keys);
  EXPECT_TRUE(has_message(r.designs[0], "A is blocked along every direction"));
  // Claiming too many keys fails as well, and naming keys by placement index works.
  o.design(0)["keys"] = {0, 1};
  r = check_output_dir(o.write("verify-keys2"));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.designs[0].keys_claimed, (Strings{"K", "A"}));
  o.design(0)["keys"] = {0};
  EXPECT_TRUE(check_output_dir(o.write("verify-keys3")).ok);
}

TEST(GeometricCheck, CatchesAStepWhosePathCollides) {
  test::OutFixture o = test::lig_out();
  // K pushed down through A and B.
  o.claim(0, {"K"}, {{{"K"}, "-z"}, {{"A"}, "-x"}});
  GeometricReport r = check_output_dir(o.write("verify-step1"));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.designs[0].first_failing_step, std::optional<std::size_t>(0));
  EXPECT_EQ(r.designs[0].steps_checked, 0u);
  EXPECT_TRUE(has_message(r.designs[0], "step 1 ([K] along -z): the path of K meets A"));
  // K lifted, then B taken downward through A's tenon.
  o.claim(0, {"K"}, {{{"K"}, "+z"}, {{"B"}, "-z"}});
  r = check_output_dir(o.write("verify-step2"));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.designs[0].first_failing_step, std::optional<std::size_t>(1));
  EXPECT_EQ(r.designs[0].steps_checked, 1u);
  EXPECT_EQ(r.designs[0].remaining, (Strings{"A", "B"}));
  EXPECT_FALSE(r.designs[0].steps[1].ok);
  // A far collision counts as much as a near one: A taken out along -x while K, whose tenon sits
  // in A's mortise, is still in place.
  o.claim(0, {"K"}, {{{"A"}, "-x"}});
  r = check_output_dir(o.write("verify-step3"));
  EXPECT_EQ(r.designs[0].first_failing_step, std::optional<std::size_t>(0));
  // Stopping early leaves two parts together.
  o.claim(0, {"K"}, {{{"K"}, "+z"}});
  r = check_output_dir(o.write("verify-step4"));
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.designs[0].first_failing_step);
  EXPECT_TRUE(has_message(r.designs[0], "2 parts are still together"));
  // B out along +x is as good as A along -x.
  o.claim(0, {"K"}, {{{"K"}, "+z"}, {{"B"}, "+x"}});
  EXPECT_TRUE(check_output_dir(o.write("verify-step5")).ok);
}

TEST(GeometricCheck, PartialMovesFollowTheWholePath) {
  test::OutFixture o = test::lig_out();
  // Lift K by 5 mm (its tenons are 4 mm long), slide it away along -x, then A along -x.
  o.design(0)["disassembly"] = {{{"parts", {"K"}}, {"direction", "+z"}, {"distance", 5}},
                                {{"parts", {"K"}}, {"direction", "-x"}},
                                {{"parts", {"A"}}, {"direction", "-x"}}};
  EXPECT_TRUE(check_output_dir(o.write("verify-partial")).ok);
  // Lifting by 3 mm leaves the tenons 1 mm deep: the slide collides.
  o.design(0)["disassembly"][0]["distance"] = 3;
  const GeometricReport r = check_output_dir(o.write("verify-partial2"));
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.designs[0].first_failing_step, std::optional<std::size_t>(1));
}

TEST(GeometricCheck, CatchesATenonThatLetsAPartOutASecondWay) {
  // A's tenon runs down to the bottom and B's mortise is open below: A now also slides out
  // along -z, so K is not the only key, and with K alone the design is not interlocking.
  const GeometricReport r = check_output_dir(test::lig_out({.slot_open_below = true}).write("verify-flipped"));
  EXPECT_FALSE(r.ok);
  const DesignGeometricReport& d = r.designs[0];
  EXPECT_TRUE(d.overlaps.empty());
  EXPECT_EQ(d.keys_found, (Strings{"K", "A"}));
  ASSERT_EQ(d.key_directions.size(), 2u);
  EXPECT_EQ(d.key_directions[1], std::vector<Direction>{Direction::NegZ});
  EXPECT_FALSE(d.keys_match);
  EXPECT_FALSE(d.interlocking_with_claimed_keys);
  EXPECT_TRUE(has_message(d, "A can move alone along [-z]"));
  EXPECT_TRUE(has_message(d, "not interlocking with the claimed keys [K]: along +z, B does not reach A"))
      << ::testing::PrintToString(d.messages);
}

TEST(GeometricCheck, CatchesTwoGroupsThatComeApartWithTheRightKeys) {
  // Two LIGs side by side along y, in plain contact: each has its key, so the keys are right,
  // but the groups separate along y, each holding non-keys.
  test::OutFixture o;
  const std::size_t d = o.add_design("twins");
  const test::LigWorld w1 = test::lig_world(), w2 = test::lig_world({}, 10);
  o.place(d, "K", w1.k, test::k_pose());
  o.place(d, "A", w1.a);
  o.place(d, "B", w1.b, {Rotation(), {um(10), 0, 0}});
  o.place(d, "K", w2.k, test::k_pose(10));
  o.place(d, "A", w2.a, {Rotation(), {0, um(10), 0}});
  o.place(d, "B", w2.b, {Rotation(), {um(10), um(10), 0}});
  o.claim(d, {"K", "K#2"}, {{{"K"}, "+z"}, {{"K#2"}, "+z"}, {{"A"}, "-x"}, {{"A#2"}, "-x"}, {{"B"}, "+x"}});
  const GeometricReport r = check_output_dir(o.write("verify-twins"));
  ASSERT_EQ(r.parts.size(), 3u);  // three common parts, each placed twice
  const DesignGeometricReport& dr = r.designs[0];
  EXPECT_EQ(dr.placements, (Strings{"K", "A", "B", "K#2", "A#2", "B#2"}));
  EXPECT_TRUE(dr.overlaps.empty());
  EXPECT_EQ(dr.keys_found, (Strings{"K", "K#2"}));
  EXPECT_TRUE(dr.keys_match);
  EXPECT_FALSE(dr.interlocking);
  EXPECT_EQ(dr.steps_checked, 5u);
  EXPECT_EQ(dr.remaining, Strings{"B#2"});
  EXPECT_FALSE(dr.ok);
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(has_message(dr, "not interlocking with the keys found [K, K#2]: along +x, A does not reach A#2"));
  // Saying so is honest: claimed not interlocking, found not interlocking.
  o.design(d)["interlocking"] = false;
  EXPECT_TRUE(check_output_dir(o.write("verify-twins2")).ok);
}

TEST(GeometricCheck, ClearanceDecidesWhatBlocks) {
  // With no clearance allowance the 0.2 mm gaps around the tenons read as free play: K also
  // slides sideways and A drops out of B, so the claimed single key is wrong.
  const std::string out = test::lig_out().write("verify-clearance");
  const GeometricReport r = check_output_dir(out, {.clearance_mm = 0});
  EXPECT_EQ(r.delta, 2);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.designs[0].keys_found, (Strings{"K", "A", "B"}));
  EXPECT_TRUE(check_output_dir(out, {.clearance_mm = 0.2}).ok);
  EXPECT_TRUE(check_output_dir(out, {.clearance_mm = 0.5}).ok);  // gaps of 0.2 still block
}

TEST(GeometricCheck, BadInputNamesTheFileAndTheReason) {
  test::OutFixture o = test::lig_out();
  std::string out = o.write("verify-bad1");
  std::filesystem::remove(out + "/parts/B.stl");
  try {
    check_output_dir(out);
    FAIL();
  } catch (const GeometricInputError& e) {
    EXPECT_EQ(e.file(), out + "/parts/B.stl");
    EXPECT_NE(e.reason().find("cannot open"), std::string::npos);
  }
  o.design(0)["placements"][1]["rotation"] = {{1, 0, 0}, {0, 1, 0}, {0, 0, -1}};  // a mirror
  out = o.write("verify-bad2");
  try {
    check_output_dir(out);
    FAIL();
  } catch (const GeometricInputError& e) {
    EXPECT_EQ(e.file(), out + "/result.json");
    EXPECT_NE(e.reason().find("designs[0].placements[1].rotation"), std::string::npos) << e.what();
  }
  o = test::lig_out();
  o.design(0)["disassembly"][0]["parts"] = {"Q"};
  EXPECT_THROW(check_output_dir(o.write("verify-bad3")), GeometricInputError);
  o = test::lig_out();
  o.design(0)["disassembly"][0]["direction"] = "up";
  EXPECT_THROW(check_output_dir(o.write("verify-bad4")), GeometricInputError);
  o = test::lig_out();
  o.result["format"] = "something/2";
  EXPECT_THROW(check_output_dir(o.write("verify-bad5")), GeometricInputError);
  out = test::lig_out().write("verify-bad6");
  test::write_bytes(out + "/result.json", "{ \"format\": ");
  EXPECT_THROW(check_output_dir(out), GeometricInputError);
}

// A 16-part design: a row of 15 blocks joined end to end by tenons along +x, under one long
// key K with a tenon down into every block. Blocks 2..14 are one common part placed 13 times.
test::OutFixture chain_out(std::size_t blocks) {
  const double c = test::kClearance;
  test::OutFixture o;
  const std::size_t d = o.add_design("chain");
  test::TestSolid k{{box_mm(0, 0, 10, 10.0 * blocks, 10, 20)}, {}};
  for (std::size_t i = 0; i < blocks; ++i) k.adds.push_back(box_mm(10.0 * i + 3, 3, 6, 10.0 * i + 7, 7, 10));
  o.place(d, "K", k, {Rotation::about_axis(2, 2), {um(10.0 * blocks), um(10), 0}});
  std::vector<std::pair<std::vector<std::string>, std::string>> steps{{{"K"}, "+z"}};
  for (std::size_t i = 0; i < blocks; ++i) {
    const double x = 10.0 * i;
    test::TestSolid b{{box_mm(x, 0, 0, x + 10, 10, 10)}, {box_mm(x + 3 - c, 3 - c, 6 - c, x + 7 + c, 7 + c, 10)}};
    if (i + 1 < blocks) b.adds.push_back(box_mm(x + 10, 3, 1, x + 13, 7, 4));
    if (i > 0) b.removes.push_back(box_mm(x, 3 - c, 1 - c, x + 3 + c, 7 + c, 4 + c));
    const std::string id = i == 0 ? "F" : (i + 1 == blocks ? "L" : "M");
    o.place(d, id, b, {Rotation(), {um(x), 0, 0}});
    if (i + 1 < blocks) steps.push_back({{id == "M" && i > 1 ? "M#" + std::to_string(i) : id}, "-x"});
  }
  o.claim(d, {"K"}, steps);
  return o;
}

TEST(GeometricCheck, SixteenPartChainPassesQuickly) {
  const test::OutFixture o = chain_out(15);
  const std::string out = o.write("verify-chain");
  const auto t0 = std::chrono::steady_clock::now();
  const GeometricReport r = check_output_dir(out);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_TRUE(r.ok) << to_text(r);
  ASSERT_EQ(r.designs.size(), 1u);
  const DesignGeometricReport& d = r.designs[0];
  EXPECT_EQ(d.placements.size(), 16u);
  EXPECT_EQ(d.keys_found, Strings{"K"});
  EXPECT_TRUE(d.interlocking);
  EXPECT_EQ(d.steps_checked, 15u);
  EXPECT_EQ(d.remaining, Strings{"L"});
  EXPECT_LT(seconds, 2.0);
  std::cout << "[ timing ] 16-part check: " << seconds << " s (report: " << r.seconds << " s)\n";
  // Take the middle block out first: it is held by its neighbours' tenons.
  test::OutFixture bad = o;
  bad.design(0)["disassembly"][1]["parts"] = {"M#7"};
  const GeometricReport rb = check_output_dir(bad.write("verify-chain-bad"));
  EXPECT_FALSE(rb.ok);
  EXPECT_EQ(rb.designs[0].first_failing_step, std::optional<std::size_t>(1));
  EXPECT_TRUE(has_message(rb.designs[0], "the path of M#7 meets M#6"))
      << ::testing::PrintToString(rb.designs[0].messages);
}

TEST(GeometricCheck, PartMeshDefects) {
  // B written as two closed shells touching at x = 5 (its own frame): the same solid, but edges
  // on the seam are used four times. A message by default, a failure when meshes must be closed.
  const test::OutFixture o = test::lig_out();
  const std::string out = o.write("verify-shells", "binary");
  const test::TestSolid& b = o.parts.at("B");
  test::TestSolid left = b, right = b;
  left.removes.push_back(box_mm(5, -1, -1, 11, 11, 11));
  right.removes.push_back(box_mm(-1, -1, -1, 5, 11, 11));
  auto tris = test::mesh_of(left);
  for (const auto& t : test::mesh_of(right)) tris.push_back(t);
  test::write_bytes(out + "/parts/B.stl", test::ascii_stl(tris));
  GeometricReport r = check_output_dir(out);
  EXPECT_TRUE(r.ok) << to_text(r);
  EXPECT_FALSE(r.parts[2].solid.closed);
  EXPECT_EQ(r.parts[2].solid.box_volume, test::volume_of(b));
  EXPECT_NE(to_text(r).find("non-manifold"), std::string::npos);
  r = check_output_dir(out, {.require_closed_meshes = true});
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.parts[2].ok);
  EXPECT_FALSE(r.designs[0].ok);
  // B inside out fails whatever the options.
  tris = test::mesh_of(b);
  for (auto& t : tris) std::swap(t[1], t[2]);
  test::write_bytes(out + "/parts/B.stl", test::binary_stl(tris));
  r = check_output_dir(out);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.parts[2].ok);
  EXPECT_TRUE(has_message(r.designs[0], "B: its mesh parts/B.stl is not a clean solid: the mesh is inside out"));
}

TEST(GeometricCheck, JsonReportHasTheDocumentedShape) {
  const GeometricReport r = check_output_dir(test::lig_out().write("verify-json"));
  const nlohmann::ordered_json j = to_json(r);
  EXPECT_TRUE(j["ok"].get<bool>());
  EXPECT_DOUBLE_EQ(j["delta_mm"].get<double>(), 0.402);
  ASSERT_EQ(j["parts"].size(), 3u);
  EXPECT_EQ(j["parts"][0]["id"], "K");
  EXPECT_EQ(j["parts"][0]["file"], "parts/K.stl");
  EXPECT_DOUBLE_EQ(j["parts"][0]["volume_mm3"].get<double>(), 2128.0);
  const auto& d = j["designs"][0];
  EXPECT_EQ(d["name"], "lig");
  EXPECT_EQ(d["keys_found"], nlohmann::json::array({"K"}));
  EXPECT_EQ(d["key_directions"]["K"], nlohmann::json::array({"+z"}));
  EXPECT_EQ(d["disassembly"]["checked"], 2);
  EXPECT_TRUE(d["disassembly"]["first_failing_step"].is_null());
  EXPECT_EQ(d["disassembly"]["remaining"], nlohmann::json::array({"B"}));
}

}  // namespace
}  // namespace rif

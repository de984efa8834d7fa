// run_verify_command: exit codes and output. The command's source is compiled into this test
// (tools/ is not a library the tests link), so its contract is checked without the CLI wiring.

#include "tools/rif/verify_command.cpp"

#include <gtest/gtest.h>

#include <sstream>

#include "verify/verify_support.hpp"

namespace rif {
namespace {

TEST(VerifyCommand, ExitCodesFollowTheVerdict) {
  std::ostringstream out, err;
  EXPECT_EQ(cli::run_verify_command(test::lig_out().write("cmd-ok"), false, 0.2, out, err), 0);
  EXPECT_NE(out.str().find("verdict: ok"), std::string::npos) << out.str();
  EXPECT_TRUE(err.str().empty());

  out.str("");
  EXPECT_EQ(cli::run_verify_command(test::lig_out({.a_without_mortise = true}).write("cmd-fail"), false, 0.2, out, err),
            1);
  EXPECT_NE(out.str().find("K and A overlap"), std::string::npos) << out.str();

  out.str("");
  const std::string missing = test::scratch_dir("cmd-missing");
  EXPECT_EQ(cli::run_verify_command(missing, false, 0.2, out, err), 2);
  EXPECT_NE(err.str().find(missing + "/result.json: cannot open file"), std::string::npos) << err.str();
  EXPECT_TRUE(out.str().empty());

  err.str("");
  EXPECT_EQ(cli::run_verify_command(missing, false, -1, out, err), 2);
  EXPECT_NE(err.str().find("--clearance"), std::string::npos);
}

TEST(VerifyCommand, JsonOutputParses) {
  std::ostringstream out, err;
  test::OutFixture o = test::lig_out();
  o.design(0)["keys"] = {"B"};
  EXPECT_EQ(cli::run_verify_command(o.write("cmd-json"), true, 0.2, out, err), 1);
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_FALSE(j["ok"].get<bool>());
  EXPECT_FALSE(j["designs"][0]["keys_match"].get<bool>());
  EXPECT_EQ(j["designs"][0]["keys_claimed"], nlohmann::json::array({"B"}));
}

}  // namespace
}  // namespace rif

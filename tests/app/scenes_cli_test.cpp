// End-to-end tests of `s2sim scenes ...`: the real binary, a real (small) SUMO split.

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <s2sim/scenarios/scene_sequence.h>
#include <s2sim/scenarios/scene_store.h>

namespace {

namespace fs = std::filesystem;

struct Result {
  int code = -1;
  std::string out;  // stdout and stderr
};

Result run(const std::string& args) {
  const std::string command =
      std::string("S2SIM_ROOT=") + S2SIM_SOURCE_DIR + " " + S2SIM_BINARY + " " + args + " 2>&1";
  Result r;
  FILE* pipe = ::popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  std::size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    r.out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class ScenesCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(
        (fs::temp_directory_path() / ("s2sim-cli-" + std::to_string(::getpid()))).string());
    fs::create_directories(*dir_);
    std::ofstream(*dir_ + "/cli.yaml")
        << "name: cli\ntarget_scenes: 25\nwarmup_s: 20\nburst_scenes: 2\nlogs:\n"
           "  - map: grid3\n    seeds: [7, 8]\n    duration_s: 40\n";
    generate_ = new Result(
        run("scenes generate --split " + *dir_ + "/cli.yaml --jobs 2 --out " + *dir_ + " --quiet"));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete generate_;
    delete dir_;
  }
  static std::string store() { return *dir_ + "/cli.sqlite"; }
  static std::string first_token() {
    return s2sim::scenarios::SceneStore::open(store()).list().front().token;
  }
  static std::string* dir_;
  static Result* generate_;
};
std::string* ScenesCli::dir_ = nullptr;
Result* ScenesCli::generate_ = nullptr;

TEST_F(ScenesCli, GenerateThenStats) {
  ASSERT_EQ(generate_->code, 0) << generate_->out;
  // (std::regex trips GCC 12's -Wmaybe-uninitialized under the sanitizers: search by hand.)
  const auto at = generate_->out.find("hash: ");
  ASSERT_NE(at, std::string::npos) << generate_->out;
  const std::string hash = generate_->out.substr(at + 6, 64);
  ASSERT_EQ(hash.find_first_not_of("0123456789abcdef"), std::string::npos) << hash;
  const Result stats = run("scenes stats " + store());
  ASSERT_EQ(stats.code, 0) << stats.out;
  EXPECT_NE(stats.out.find("\n25 scenes\n"), std::string::npos) << stats.out;
  EXPECT_NE(stats.out.find("hash: " + hash), std::string::npos) << stats.out;
  EXPECT_NE(stats.out.find("grid3"), std::string::npos);
  EXPECT_NE(stats.out.find("straight"), std::string::npos);
  EXPECT_NE(stats.out.find("vehicle"), std::string::npos);
  EXPECT_NE(stats.out.find("ego speed at t0"), std::string::npos);
  // Bursts of 2 scenes 0.5 s apart: the predecessor count is the store's.
  const auto listed = s2sim::scenarios::SceneStore::open(store()).list();
  const std::size_t pairs = s2sim::scenarios::scenes_with_predecessor(listed);
  EXPECT_GE(pairs, 8u);
  EXPECT_NE(stats.out.find(
                "with a scene 0.5 s earlier (same log and ego): " + std::to_string(pairs) + " ("),
            std::string::npos)
      << stats.out;
  // A split name resolves in --data.
  EXPECT_EQ(run("scenes stats cli --data " + *dir_).out, stats.out);
}

TEST_F(ScenesCli, ListAndShow) {
  ASSERT_EQ(generate_->code, 0) << generate_->out;
  const Result list = run("scenes list " + store());
  ASSERT_EQ(list.code, 0) << list.out;
  EXPECT_EQ(std::count(list.out.begin(), list.out.end(), '\n'), 26);  // header + 25
  const std::string token = first_token();
  const Result show = run("scenes show " + store() + " " + token);
  ASSERT_EQ(show.code, 0) << show.out;
  EXPECT_NE(show.out.find("scene " + token), std::string::npos);
  EXPECT_NE(show.out.find("human future"), std::string::npos);
  const Result missing = run("scenes show " + store() + " 0000000000000000");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("no scene with token 0000000000000000"), std::string::npos);
}

TEST_F(ScenesCli, HandEditedSceneRoundTripsExactly) {
  ASSERT_EQ(generate_->code, 0) << generate_->out;
  const std::string token = first_token();
  const std::string json = *dir_ + "/scene.json";
  ASSERT_EQ(run("scenes export " + store() + " " + token + " --json -o " + json).code, 0);
  const std::string before = s2sim::scenarios::SceneStore::open(store()).metadata().split_hash;
  // Importing an unchanged export keeps the split hash.
  Result imported = run("scenes import " + json + " --into " + store());
  ASSERT_EQ(imported.code, 0) << imported.out;
  EXPECT_NE(imported.out.find("replaced scene " + token), std::string::npos);
  EXPECT_NE(imported.out.find("hash: " + before), std::string::npos) << imported.out;
  // A hand edit: another command and a nudged future pose.
  std::string text = read(json);
  const auto command = text.find("\"driving_command\": \"");
  ASSERT_NE(command, std::string::npos);
  const auto end = text.find('"', command + 20);
  text.replace(command + 20, end - command - 20, "unknown");
  const auto ego = text.find("\"ego\": [\n    [");
  text.insert(ego + 14, "12345.678901234567, ");
  text.erase(text.find(',', ego + 14 + 20),
             text.find(',', text.find(',', ego + 14 + 20) + 1) - text.find(',', ego + 14 + 20));
  std::ofstream(json) << text;
  imported = run("scenes import " + json + " --into " + store());
  ASSERT_EQ(imported.code, 0) << imported.out;
  EXPECT_EQ(imported.out.find("hash: " + before), std::string::npos);
  const Result exported = run("scenes export " + store() + " " + token + " --json");
  ASSERT_EQ(exported.code, 0);
  EXPECT_EQ(exported.out, text);
}

TEST_F(ScenesCli, BadInputIsOneLineAndExitCode2) {
  const Result missing = run("scenes stats " + *dir_ + "/nothing.sqlite");
  EXPECT_EQ(missing.code, 2);
  EXPECT_EQ(std::count(missing.out.begin(), missing.out.end(), '\n'), 1) << missing.out;
  EXPECT_NE(missing.out.find("s2sim: error: " + *dir_ + "/nothing.sqlite: no such scene store"),
            std::string::npos)
      << missing.out;
  std::ofstream(*dir_ + "/junk.sqlite") << "junk";
  EXPECT_EQ(run("scenes list " + *dir_ + "/junk.sqlite").code, 2);
  std::ofstream(*dir_ + "/nan.json") << "{\"format\": \"s2sim.scene\", \"t0_us\": NaN}";
  const Result nan = run("scenes import " + *dir_ + "/nan.json --into " + store());
  EXPECT_EQ(nan.code, 2);
  EXPECT_NE(nan.out.find("nan.json: invalid JSON"), std::string::npos) << nan.out;
  std::ofstream(*dir_ + "/bad.yaml") << "name: bad\ntarget_scenes: 3\nlogs:\n  - map: nowhere\n"
                                        "    seeds: [1]\n    duration_s: 30\n";
  const Result bad = run("scenes generate --split " + *dir_ + "/bad.yaml --out " + *dir_);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.out.find("bad.yaml:4: logs[0].map: unknown map \"nowhere\""), std::string::npos)
      << bad.out;
  EXPECT_FALSE(fs::exists(*dir_ + "/bad.sqlite"));
}

TEST_F(ScenesCli, InterruptedGenerationLeavesNothing) {
  const std::string out = *dir_ + "/interrupted";
  fs::create_directories(out);
  std::ofstream(*dir_ + "/long.yaml") << "name: long\ntarget_scenes: 5000\nlogs:\n"
                                         "  - map: lust_city_centre\n    seeds: \"1-40\"\n"
                                         "    duration_s: 300\n";
  const std::string split = *dir_ + "/long.yaml";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setenv("S2SIM_ROOT", S2SIM_SOURCE_DIR, 1);
    ::execl(S2SIM_BINARY, S2SIM_BINARY, "scenes", "generate", "--split", split.c_str(), "--jobs",
            "2", "--out", out.c_str(), "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  // Interrupt once the work directory exists (the maps are loaded and the workers start SUMO),
  // not after a fixed delay, which on a busy machine could come before the signal handlers.
  const auto working = [&] {
    for (const auto& entry : fs::directory_iterator(out)) {
      if (entry.path().filename().string().rfind(".s2sim-generate-", 0) == 0) return true;
    }
    return false;
  };
  for (int i = 0; i < 1200 && !working(); ++i) ::usleep(100'000);
  ASSERT_TRUE(working()) << "no work directory in " << out << " after 120 s";
  ::usleep(500'000);  // the workers are running SUMO
  ::kill(pid, SIGINT);
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_TRUE(fs::is_empty(out));  // no store, no .tmp, no work directory
}

}  // namespace

namespace {

TEST_F(ScenesCli, EvalWarnsWhenTheStoreCameFromAnotherVersionOfTheDefinition) {
  ASSERT_EQ(generate_->code, 0) << generate_->out;
  const std::string yaml = *dir_ + "/cli.yaml";
  const std::string eval = "eval --split " + yaml + " --data " + *dir_ +
                           " --policy constant_velocity --limit 2 --progress none --out ";
  const Result same = run(eval + *dir_ + "/run-same");
  ASSERT_EQ(same.code, 0) << same.out;
  EXPECT_EQ(same.out.find("warning:"), std::string::npos) << same.out;
  // The same split with one more second of warm-up is another definition: the store is stale.
  const std::string original = read(yaml);
  std::ofstream(yaml) << "name: cli\ntarget_scenes: 25\nwarmup_s: 21\nburst_scenes: 2\nlogs:\n"
                         "  - map: grid3\n    seeds: [7, 8]\n    duration_s: 40\n";
  const Result stale = run(eval + *dir_ + "/run-stale");
  std::ofstream(yaml) << original;
  ASSERT_EQ(stale.code, 0) << stale.out;
  EXPECT_NE(stale.out.find("s2sim: warning: " + store() +
                           " was generated from another version of " + yaml),
            std::string::npos)
      << stale.out;
  EXPECT_NE(stale.out.find("regenerate with `s2sim scenes generate --split " + yaml + " --force`"),
            std::string::npos)
      << stale.out;
}

}  // namespace

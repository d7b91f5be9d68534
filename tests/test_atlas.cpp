// The escape atlas (issue 14): its chunk layout, the manifest and the folder
// rules, horizon verdicts derived from one run, and the command's bytes being
// independent of the thread count and of the order chunks were committed in.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <unistd.h>

#include "qwell/atlas/atlas_assembly.hpp"
#include "qwell/atlas/atlas_grid.hpp"
#include "qwell/atlas/atlas_layers.hpp"
#include "qwell/atlas/atlas_manifest.hpp"
#include "qwell/atlas/chunk_store.hpp"
#include "run_command.hpp"

namespace qwell::atlas {

namespace fs = std::filesystem;

namespace {
ExactDecimal dec(const char* s) { return *ExactDecimal::parse(s); }

AtlasSpec small_spec() {
  AtlasSpec s;
  s.Omega_text = "1.1:1.2:3";
  s.f_text = "0.2:0.25:2";
  s.Omegas = {dec("1.1"), dec("1.15"), dec("1.2")};
  s.fs = {dec("0.2"), dec("0.25")};
  s.horizons = {dec("40"), dec("60")};
  return s;
}

fs::path fresh_folder(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("qwell-test-atlas-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every regular file under `root`, by relative path.
std::map<std::string, std::string> folder_bytes(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) files[fs::relative(e.path(), root).string()] = slurp(e.path());
  return files;
}
}  // namespace

TEST(AtlasGrid, ChunksComeInAFixedLayerOrderWithStableNames) {
  AtlasSpec s = small_spec();
  s.ensemble = 4;
  s.lines.Omegas = {dec("1.1"), dec("1.2")};
  s.lines.levels = 3;  // levels 0..3: four chunks per line
  const auto chunks = atlas_chunks(s);
  ASSERT_EQ(chunks.size(), 3u + 6u + 8u);
  EXPECT_EQ(chunk_name(chunks[0]), "escape-00000");
  EXPECT_EQ(chunk_name(chunks[2]), "escape-00002");
  EXPECT_EQ(chunk_name(chunks[3]), "ensemble-00000");
  EXPECT_EQ(chunk_name(chunks[8]), "ensemble-00005");
  EXPECT_EQ(chunk_name(chunks[9]), "lines-00000");
  EXPECT_EQ(chunk_name(chunks.back()), "lines-00007");
  EXPECT_EQ(atlas_layers(s).size(), 3u);
  EXPECT_EQ(atlas_layers(small_spec()).size(), 1u);
}

TEST(AtlasGrid, HorizonsMustBeIncreasingPositiveDecimals) {
  std::string error;
  EXPECT_EQ(parse_horizons("100,300,1000", error).size(), 3u);
  EXPECT_TRUE(parse_horizons("300,100", error).empty());
  EXPECT_NE(error.find("increasing"), std::string::npos);
  EXPECT_TRUE(parse_horizons("100,,300", error).empty());
  EXPECT_TRUE(parse_horizons("-5", error).empty());
}

TEST(AtlasManifest, NamesTheKeyThatDiffers) {
  const AtlasSpec a = small_spec();
  AtlasSpec b = a;
  b.horizons.push_back(dec("100"));
  EXPECT_EQ(manifest_difference(atlas_manifest(a, "0.1.0"), atlas_manifest(a, "0.1.0")), "");
  EXPECT_NE(manifest_difference(atlas_manifest(a, "0.1.0"), atlas_manifest(b, "0.1.0")).find("'horizons'"),
            std::string::npos);
  EXPECT_NE(manifest_difference(atlas_manifest(a, "0.1.0"), atlas_manifest(a, "0.2.0")).find("'qwell_version'"),
            std::string::npos);
  EXPECT_NE(manifest_difference("{not json", atlas_manifest(a, "0.1.0")), "");
}

TEST(ChunkStore, RefusesNonEmptyFoldersAndOtherManifests) {
  const fs::path dir = fresh_folder("store");
  const std::string manifest = atlas_manifest(small_spec(), "0.1.0");
  {
    ChunkStore store(dir, manifest, false);
    store.commit("escape-00000", "a\n");
    EXPECT_TRUE(store.has("escape-00000"));
    EXPECT_FALSE(store.has("escape-00001"));
  }
  EXPECT_EQ(slurp(dir / "manifest.json"), manifest);
  EXPECT_THROW(ChunkStore(dir, manifest, false), StoreRefused);  // not empty, no --resume
  AtlasSpec other = small_spec();
  other.max_digits = 200;
  EXPECT_THROW(ChunkStore(dir, atlas_manifest(other, "0.1.0"), true), StoreRefused);
  // A temporary file of a killed run is never a chunk, and is removed on resume.
  std::ofstream(dir / "chunks" / ".escape-00001.csv.qwell-partial-99999") << "half";
  ChunkStore resumed(dir, manifest, true);
  EXPECT_EQ(resumed.read("escape-00000"), "a\n");
  EXPECT_FALSE(resumed.has("escape-00001"));
  EXPECT_FALSE(fs::exists(dir / "chunks" / ".escape-00001.csv.qwell-partial-99999"));
  const fs::path stranger = fresh_folder("stranger");
  fs::create_directories(stranger);
  std::ofstream(stranger / "notes.txt") << "mine";
  EXPECT_THROW(ChunkStore(stranger, manifest, true), StoreRefused);
  fs::remove_all(dir);
  fs::remove_all(stranger);
}

// Hand-made runs: the verdict before each horizon follows from t_escape and its digits.
TEST(AtlasAssembly, HorizonVerdictsFollowFromOneRunAndNeverGuess) {
  AtlasSpec s;
  s.Omegas = {dec("1.1")};
  s.fs = {dec("0.2"), dec("0.25"), dec("0.3")};
  s.horizons = {dec("40"), dec("50.00001"), dec("60")};
  const std::string header = csv_line(chunk_fields(Layer::escape));
  // escapes at 50.000012 (7 digits agreed: +-1e-5 about), never escapes, unresolved.
  const std::string chunk = header +
                            "1.1,0.2,60,true,50.000012,7,converged,40,1,1,20,0.5,0.5,0.2,MMpi,\n"
                            "1.1,0.25,60,false,,,converged,40,0.9,0.6,20,0.5,0.5,0.2,MMpi,\n"
                            "1.1,0.3,60,true,55.1,0,unresolved,400,1,1,20,0.5,0.5,0.2,MMpi,\n";
  const auto files = assemble_atlas(s, [&](const ChunkId&) { return chunk; });
  ASSERT_EQ(files[0].first, "escape.csv");
  std::istringstream rows(files[0].second);
  std::string line;
  std::vector<std::vector<std::string>> cells;
  std::getline(rows, line);
  while (std::getline(rows, line)) cells.push_back(split_csv_line(line));
  ASSERT_EQ(cells.size(), 9u);
  // f = 0.2: not before 40, within the digits of 50.00001 (unresolved), before 60.
  EXPECT_EQ(cells[0][3], "false");
  EXPECT_EQ(cells[1][6], "unresolved");
  EXPECT_EQ(cells[1][3], "");
  EXPECT_EQ(cells[2][3], "true");
  EXPECT_EQ(cells[2][4], "50.000012");
  for (int k = 3; k < 6; ++k) EXPECT_EQ(cells[static_cast<std::size_t>(k)][3], "false");
  for (int k = 6; k < 9; ++k) EXPECT_EQ(cells[static_cast<std::size_t>(k)][6], "unresolved");
  // first_beat.csv: ratio first_beat_max_energy / xi_tilde.
  ASSERT_EQ(files[1].first, "first_beat.csv");
  EXPECT_NE(files[1].second.find("1.1,0.2,20,0.5,0.5,1,0,"), std::string::npos) << files[1].second;
}

// Chunks committed in opposite orders (as threads or ranks may finish them) assemble to the same bytes.
TEST(AtlasAssembly, CommitOrderDoesNotChangeAByte) {
  AtlasInputs in;
  in.spec = small_spec();
  in.spec.Omegas = {dec("1.1"), dec("1.2")};
  in.spec.fs = {dec("0.25")};
  in.spec.horizons = {dec("15"), dec("20")};
  in.spec.ensemble = 2;
  in.spec.ensemble_T = dec("15");
  in.spec.lines.Omegas = {dec("1.1")};
  in.spec.lines.f_lo = dec("0.24");
  in.spec.lines.f_hi = dec("0.26");
  in.spec.lines.levels = 1;
  in.spec.lines.T = dec("15");
  in.analysis.assign(in.spec.points(), PointAnalysis{"0.5", "0.2", "MMpi", -1});
  const auto chunks = atlas_chunks(in.spec);
  std::vector<std::string> bytes;
  for (const auto& c : chunks) bytes.push_back(compute_chunk(in, c));
  const fs::path forward = fresh_folder("forward"), backward = fresh_folder("backward");
  const std::string manifest = atlas_manifest(in.spec, "0.1.0");
  ChunkStore a(forward, manifest, false), b(backward, manifest, false);
  for (std::size_t i = 0; i < chunks.size(); ++i) {
    a.commit(chunk_name(chunks[i]), bytes[i]);
    b.commit(chunk_name(chunks[chunks.size() - 1 - i]), bytes[chunks.size() - 1 - i]);
  }
  const auto files_a = assemble_atlas(in.spec, [&](const ChunkId& c) { return a.read(chunk_name(c)); });
  const auto files_b = assemble_atlas(in.spec, [&](const ChunkId& c) { return b.read(chunk_name(c)); });
  EXPECT_EQ(files_a, files_b);
  ASSERT_EQ(files_a.size(), 6u);  // escape, first_beat, ensemble, ensemble_samples, lines, lines_summary
  EXPECT_EQ(files_a[2].first, "ensemble.csv");
  EXPECT_EQ(files_a[5].first, "lines_summary.csv");
  // Recomputing a chunk gives its bytes again (compute is pure).
  EXPECT_EQ(compute_chunk(in, chunks[1]), bytes[1]);
  fs::remove_all(forward);
  fs::remove_all(backward);
}

// The command: the same folder bytes with 1 and 2 threads, and usable-input rules.
TEST(AtlasCommand, ThreadCountDoesNotChangeAByte) {
  const fs::path one = fresh_folder("one"), two = fresh_folder("two");
  const std::string grid = "atlas --quiet --Omega 1.1:1.2:3 --f 0.2:0.25:2 --T 30,60 --out ";
  const auto a = qwell::testing::run(grid + one.string() + " --threads 1");
  const auto b = qwell::testing::run(grid + two.string() + " --threads 2");
  EXPECT_EQ(a.exit_code, 0) << a.output;
  EXPECT_EQ(b.exit_code, 0) << b.output;
  const auto files = folder_bytes(one);
  EXPECT_EQ(files, folder_bytes(two));
  ASSERT_TRUE(files.count("escape.csv"));
  EXPECT_EQ(std::count(files.at("escape.csv").begin(), files.at("escape.csv").end(), '\n'), 1 + 6 * 2);
  EXPECT_TRUE(files.count("chunks/escape-00002.csv"));
  // A finished run resumed computes nothing and changes nothing.
  const auto c = qwell::testing::run(grid + one.string() + " --threads 1 --resume");
  EXPECT_EQ(c.exit_code, 0) << c.output;
  EXPECT_EQ(folder_bytes(one), files);
  // Non-empty without --resume, and --resume with another horizon list: bad input, naming it.
  const auto d = qwell::testing::run(grid + one.string());
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_NE(d.output.find("--resume"), std::string::npos) << d.output;
  const auto e = qwell::testing::run("atlas --quiet --Omega 1.1:1.2:3 --f 0.2:0.25:2 --T 30 --resume --out " + one.string());
  EXPECT_EQ(e.exit_code, 2);
  EXPECT_NE(e.output.find("'horizons'"), std::string::npos) << e.output;
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST(AtlasCommand, RejectsMalformedOptions) {
  const fs::path dir = fresh_folder("bad");
  for (const char* bad : {"--T 300,100", "--T 100 --Omega 1.2:1.1:3", "--T 100 --ensemble -3",
                                 "--T 100 --lines 1.1 --line-levels 99", "--T 100 --lines 1.2,1.1", "--T 100 --threads 0",
                                 "--T 100,1e9", "--T 100 --ensemble 2 --ensemble-T 100001"}) {
    const auto r = qwell::testing::run(std::string("atlas --quiet ") + bad + " --out " + dir.string());
    EXPECT_EQ(r.exit_code, 2) << bad << "\n" << r.output;
  }
  EXPECT_FALSE(fs::exists(dir));
}

// An --out that cannot be created is the user's input (exit 2, naming it), not an internal error.
TEST(AtlasCommand, RefusesAnOutFolderItCannotCreate) {
  const auto r = qwell::testing::run("atlas --quiet --T 10 --Omega 1.1:1.1:1 --f 0.2:0.2:1 --out /proc/qwell-atlas/out");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--out: cannot create the folder /proc/qwell-atlas/out"), std::string::npos) << r.output;
}

}  // namespace qwell::atlas

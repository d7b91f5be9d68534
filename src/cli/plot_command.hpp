// `qwell plot [FIGURE...]`: the paper's figures, drawn by gnuplot from data
// files that qwell writes (reference tables and model samples), one script
// per figure.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace qwell::cli {

struct PlotOptions {
  std::vector<std::string> figures;  // empty: every figure that can be drawn
  std::string out = "tables/figures";
  std::string simulation = "tables/simulation";  // the committed reference runs (Figs. 13-15)
  std::string atlas = "tables/atlas";            // the committed escape atlas (the atlas figure)
  std::vector<std::string> formats{"svg", "png"};
  bool script_only = false;
};

void setup_plot(CLI::App& app, PlotOptions& options);
int run_plot(const PlotOptions& options);

}  // namespace qwell::cli

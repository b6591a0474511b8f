// inkshape: the modelling commands of the core on files (sketches and sessions in, meshes out).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli_output.h"
#include "complete_command.h"
#include "inflate_command.h"
#include "inkshape/core/io/scene_export.h"
#include "inkshape/util/allocator_policy.h"
#include "run_command.h"

namespace {

using namespace inkshape::cli;

const char* const kPressureHelp =
    "blobs: the stroke's mean pressure sets the blob's depth, 0.4 to 1.6 of the seed's (docs/implicit_surfaces.md §6)";

/// Every command line's values; the subcommands fill theirs.
struct CommandLine {
  std::string sketch_path, mode, session_path, save, complete_path;
  Outputs inflate_out, run_out;
  ContourFlags contour;
  CompleteFlags complete;
  bool pressure_depth = false;
  std::vector<CLI::Option*> contour_options;
};

CLI::App* add_inflate(CLI::App& app, CommandLine& c) {
  auto* inflate = app.add_subcommand(
      "inflate",
      "blobs: inflate every closed stroke into a blob, with automatic hierarchy (seed ch. 4); contour: complete the "
      "drawing's hidden contours and build its smooth closed surface (seed ch. 3)");
  inflate->add_option("SKETCH", c.sketch_path, "sketch/1 JSON document")->required()->check(CLI::ExistingFile);
  inflate->add_option("--mode", c.mode, "modelling mode: blobs or contour (default: the sketch's own mode)")
      ->check(CLI::IsMember({"blobs", "contour", "curves"}));
  c.contour_options = {
      inflate->add_option("--alternative", c.contour.alternative, "contour mode: the completion to build, 1 the best")
          ->check(CLI::Range(1, 16)),
      inflate
          ->add_option("--inflation", c.contour.inflation,
                       "contour mode: energy (Poisson heights, the default) or mass-spring (seed §3.7.1)")
          ->check(CLI::IsMember({"energy", "mass-spring"})),
      inflate->add_flag("--remesh", c.contour.remesh,
                        "contour mode: remesh the surface isotropically, contours kept (seed §3.7.1; slower, "
                        "even triangles)"),
      inflate->add_flag("--flat-rings", c.contour.flat_rings,
                        "contour mode: keep a ring (a torus, two nested loops) flat in the drawing's plane instead "
                        "of tilting it into the plane where its rims are most compact (an ellipse seen as a "
                        "tilted circle; docs/contour_surfaces.md §5)")};
  inflate->add_flag("--pressure-depth", c.pressure_depth, kPressureHelp);
  inflate->add_option("-o,--output", c.inflate_out.meshes, "mesh file(s) to write: .obj, .ply, .stl or .glb")
      ->required();
  inflate->add_option("--report", c.inflate_out.report,
                      "JSON report: per part vertex/face counts, closed, manifold, genus, parent; timings; in contour "
                      "mode also the completion, every stage's time and the self-intersection count");
  return inflate;
}

CLI::App* add_run(CLI::App& app, CommandLine& c) {
  auto* run = app.add_subcommand("run", "replay a session/1 document (strokes and operations) and write the model");
  run->add_option("SESSION", c.session_path, "session/1 (or sketch/1) JSON document")
      ->required()
      ->check(CLI::ExistingFile);
  run->add_option("-o,--output", c.run_out.meshes, "mesh file(s) to write: .obj, .ply, .stl or .glb")->required();
  run->add_option("--report", c.run_out.report, "JSON report (as for inflate)");
  run->add_option("--save", c.save, "write the session as replayed (session/1) to this file");
  run->add_flag("--pressure-depth", c.pressure_depth, kPressureHelp);
  return run;
}

CLI::App* add_complete(CLI::App& app, CommandLine& c) {
  auto* complete = app.add_subcommand(
      "complete", "figural completion of a contour drawing (seed §3.4): tees, cusps, hidden contours, Huffman labels");
  complete->add_option("SKETCH", c.complete_path, "sketch/1 JSON document of visible contours")
      ->required()
      ->check(CLI::ExistingFile);
  complete->add_flag(
      "--json", c.complete.as_json,
      "print tees, cusps, hidden contours (Bezier control points and labels), labeled edges and energies as JSON");
  complete->add_option("--svg", c.complete.svg,
                       "draw the configurations (visible black, hidden label 1 blue, label 2 red), one panel each");
  complete->add_option("--alternatives", c.complete.alternatives, "configurations to return, best first")
      ->capture_default_str()
      ->check(CLI::Range(1, 16));
  complete->add_option("--beam", c.complete.beam, "beam width of the search")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  return complete;
}

/// The output formats, checked before any work is done.
int check_outputs(const CommandLine& c) {
  for (const auto* outs : {&c.inflate_out.meshes, &c.run_out.meshes})
    for (const std::string& p : *outs) {
      try {
        (void)inkshape::core::mesh_format_for(p);
      } catch (const std::exception& e) {
        return fail(e.what());
      }
    }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  static_cast<void>(inkshape::util::keep_freed_memory());  // speed only: a session's operations reuse each other's memory
  CLI::App app{"inkshape: sketch-based modelling on files (sketch/1 and session/1 documents in, meshes out)"};
  app.require_subcommand(1);
  CommandLine c;
  const CLI::App* inflate = add_inflate(app, c);
  const CLI::App* run = add_run(app, c);
  const CLI::App* complete = add_complete(app, c);
  CLI11_PARSE(app, argc, argv);
  if (const int status = check_outputs(c); status != 0) return status;
  for (const CLI::Option* o : c.contour_options) c.contour.given = c.contour.given || o->count() > 0;
  if (*inflate) return inflate_command(c.sketch_path, c.mode, c.contour, c.pressure_depth, c.inflate_out);
  if (*run) return run_command(c.session_path, c.run_out, c.save, c.pressure_depth);
  if (*complete) return complete_command(c.complete_path, c.complete);
  return 0;
}

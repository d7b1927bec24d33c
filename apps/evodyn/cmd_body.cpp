// evodyn body: write a varied insect MJCF (other leg count, lengths, hips, masses,
// hip range, velocity decay, stance force, swing dynamics) from the shipped insect or another
// template, or the body a genome with body genes evolved (a walker's or a chemotaxis agent's).
#include <iostream>

#include "command.hpp"
#include "evodyn/experiment/experiment.hpp"
#include "evodyn/io/atomic_file.hpp"
#include "evodyn/tasks/chemotaxis/task.hpp"
#include "evodyn/tasks/walker/task.hpp"
#include "evodyn/tasks/walker/varied_insect.hpp"

namespace evodyn::cli {
namespace {

struct WrittenBody {
  std::string xml;
  std::string summary;  // after "wrote FILE: "
};

std::string legs_summary(const std::vector<std::string>& legs) {
  std::string text = std::to_string(legs.size()) + " legs (";
  for (std::size_t i = 0; i < legs.size(); ++i) text += (i ? " " : "") + legs[i];
  return text + ")";
}

std::string no_genes(const std::string& path, const GenomeRecord& genome) {
  return path + ": the genome has no body genes: its body is task.model = " + genome.config.get_string("task.model");
}

// The body a genome's body genes make from its experiment's MJCF, checked to load as its task's
// body: an insect with legs, or a chemotaxis world MuJoCo compiles.
WrittenBody genome_body(const std::string& path, const std::string& out) {
  const GenomeRecord genome = read_genome(path, tasks());
  if (genome.config.task_name() == "chemotaxis") {
    const ChemotaxisModel model(genome.config);
    const ChemotaxisGenomeBodies* bodies = model.genome_bodies();
    if (!bodies) throw Error(no_genes(path, genome));
    const auto values = model.body_gene_values(genome.parameters);
    const std::string genes = bodies->genes().describe(values);
    return {bodies->checked_xml(values, out + " (from " + path + ", body genes " + genes + ")"),
            "chemotaxis agent with " + genes};
  }
  const auto model = load_walker_model(genome.config);
  const GenomeBodies* bodies = model->genome_bodies();
  if (!bodies) throw Error(no_genes(path, genome));
  const auto values = model->body_gene_values(genome.parameters);
  const VariedInsect insect =
      bodies->checked_insect(values, out + " (from " + path + ", body genes " + bodies->genes().describe(values) + ")");
  return {insect.xml, legs_summary(insect.legs)};
}

}  // namespace

Command body_command() {
  return {"body", "Write a varied insect MJCF: legs per side, leg length, hips, masses, hip range, velocity decay, leg dynamics; or a genome's evolved body", [](CLI::App& app) {
  struct Options {
    std::string from = "insect.xml", out, genome;
    InsectVariation variation;
  };
  auto o = std::make_shared<Options>();
  std::vector<CLI::Option*> variation = {
      app.add_option("--from", o->from, "Template MJCF (default: the shipped mjcf/insect.xml)"),
      app.add_option("--legs", o->variation.legs_per_side, "Legs per side, 1..5 (hips spaced evenly over the template's hip span)"),
      app.add_option("--leg-length", o->variation.leg_length, "Hip-to-foot length"),
      app.add_option("--hip-spacing", o->variation.hip_spacing, "Fore-aft distance between adjacent segments"),
      app.add_option("--hip-width", o->variation.hip_width, "Lateral distance between the left and right hips"),
      app.add_option("--torso-mass", o->variation.torso_mass, "Mass of the torso"),
      app.add_option("--velocity-decay", o->variation.velocity_decay,
                     "Damping of the torso's forward slide (the paper's velocity-decay term; 0 = none, as Beer's leg code)"),
      app.add_option("--foot-mass", o->variation.foot_mass, "Mass of each foot"),
      app.add_option("--range", o->variation.hip_range, "Hip angle limit r: range [-r, r], radians"),
      app.add_option("--stance-force", o->variation.stance_force,
                     "Force on the body per unit command of a stance leg (Beer's MaxLegForce is 0.05)"),
      app.add_option("--swing-acceleration", o->variation.swing_acceleration,
                     "A swinging leg's angular acceleration at full command (Beer's code: 0.5 x 0.05 = 0.025)"),
      app.add_option("--swing-speed", o->variation.swing_speed,
                     "A swinging leg's terminal angular speed at full command; 0 = undamped (Beer's code)")};
  CLI::Option* from_genome = app.add_option(
      "--from-genome", o->genome,
      "A genome file (best.json) evolved with body genes (walker or chemotaxis): write the body they make from its "
      "experiment's MJCF");
  for (CLI::Option* option : variation) from_genome->excludes(option);
  app.add_option("--out", o->out, "Output MJCF file")->required();
  return CommandRun([o] {
    WrittenBody body;
    if (o->genome.empty()) {
      VariedInsect insect = make_varied_insect(o->from, o->variation, o->out);
      body = {std::move(insect.xml), legs_summary(insect.legs)};
    } else {
      body = genome_body(o->genome, o->out);
    }
    write_file_atomically(o->out, body.xml);
    std::cout << "wrote " << o->out << ": " << body.summary << "\n";
    return 0;
  });
}};
}

}  // namespace evodyn::cli

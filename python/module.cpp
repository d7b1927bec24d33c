// The Python module `evodyn`: configs, genomes, scores, played trials, analyses, evolution runs
// and bodies, on the same library calls the CLI makes, so both give the same numbers.
#include "bindings.hpp"

PYBIND11_MODULE(evodyn, m) {
  using namespace evodyn::python;
  m.doc() = "Evolve CTRNN controllers for MuJoCo bodies (Beer & Gallagher 1992)";
  find_shipped_files();
  bind_errors(m);
  bind_config(m);
  bind_genome(m);
  bind_episodes(m);
  bind_analysis(m);
  bind_evolution(m);
  bind_body(m);
  bind_render(m);
  bind_python_task(m);
}

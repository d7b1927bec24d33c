#include "evodyn/tasks/walker/varied_insect.hpp"

#include "evodyn/base/read_file.hpp"

namespace evodyn {

CompiledInsect compile_insect(const std::string& xml, const std::string& name, const std::filesystem::path& as_file) {
  ModelPtr model = load_model_from_string(xml, name, as_file);
  InsectLayout layout = InsectLayout::from_model(model.get(), name);
  return {std::move(model), std::move(layout)};
}

VariedInsect make_varied_insect(const std::string& from, const InsectVariation& variation, const std::string& out) {
  const std::filesystem::path source = resolve_model_path(from);
  VariedInsect body{generate_insect(read_file(source), from, variation), {}};
  // A body MuJoCo cannot load or the walker cannot read legs from is refused, not handed on.
  body.legs = compile_insect(body.xml, out, std::filesystem::absolute(source)).layout.labels();
  return body;
}

}  // namespace evodyn

#include "validate/glslang_compiler.h"

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <mutex>
#include <regex>
#include <sstream>

namespace toonc {
namespace {

void ensure_glslang_initialized() {
  static std::once_flag once;
  std::call_once(once, [] {
    glslang::InitializeProcess();
    std::atexit([] { glslang::FinalizeProcess(); });
  });
}

// glslang's log lines read "ERROR: <name>:<line>: <message>"; rewrite each as
// "<display_path>:<line>:1: error: <message>".
std::vector<std::string> positioned_messages(const std::string& log, const std::string& display_path) {
  static const std::regex line_re(R"(^(ERROR|WARNING): (?:[^:]*):(\d+): (.*)$)");
  std::vector<std::string> out;
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    std::smatch m;
    if (line.find("compilation terminated") != std::string::npos) continue;  // follows a real error
    if (std::regex_match(line, m, line_re)) {
      std::string severity = m[1] == "ERROR" ? "error" : "warning";
      out.push_back(display_path + ":" + m[2].str() + ":1: " + severity + ": " + m[3].str());
    } else if (line.rfind("ERROR: ", 0) == 0 && line.find("compilation errors") == std::string::npos) {
      out.push_back(display_path + ": error: " + line.substr(7));
    }
  }
  return out;
}

}  // namespace

void prepare_compiler(SourceLanguage language) {
  static std::once_flag glsl, hlsl;
  std::call_once(language == SourceLanguage::Hlsl ? hlsl : glsl, [language] {
    // glslang builds the tables of every stage of a language at once, on the first compile.
    const char* source = language == SourceLanguage::Hlsl ? "float4 main() : SV_Target { return 0; }\n"
                                                          : "#version 450\nvoid main() {}\n";
    compile_to_spirv(source, language, ShaderStage::Fragment, "main", "<prepare>");
  });
}

ShaderStage stage_from_name(const std::string& stage) {
  return stage == "vertex" ? ShaderStage::Vertex : ShaderStage::Fragment;
}

CompileOutput compile_to_spirv(const std::string& source, SourceLanguage language, ShaderStage stage,
                               const std::string& entry, const std::string& display_path) {
  ensure_glslang_initialized();
  CompileOutput result;
  EShLanguage lang = stage == ShaderStage::Vertex ? EShLangVertex : EShLangFragment;
  bool hlsl = language == SourceLanguage::Hlsl;

  glslang::TShader shader(lang);
  const char* text = source.c_str();
  int length = static_cast<int>(source.size());
  const char* name = display_path.c_str();
  shader.setStringsWithLengthsAndNames(&text, &length, &name, 1);
  shader.setEnvInput(hlsl ? glslang::EShSourceHlsl : glslang::EShSourceGlsl, lang, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
  if (hlsl) shader.setEntryPoint(entry.c_str());
  auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules |
                                           (hlsl ? EShMsgReadHlsl | EShMsgHlslOffsets : 0));

  if (!shader.parse(GetDefaultResources(), hlsl ? 500 : 450, false, messages)) {
    result.messages = positioned_messages(shader.getInfoLog(), display_path);
    if (result.messages.empty()) result.messages.push_back(display_path + ": error: " + shader.getInfoLog());
    return result;
  }
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) {
    result.messages = positioned_messages(program.getInfoLog(), display_path);
    if (result.messages.empty()) result.messages.push_back(display_path + ": error: link failed: " + program.getInfoLog());
    return result;
  }
  // glslang only warns when the HLSL entry point does not exist, and then emits an empty one.
  std::string link_log = program.getInfoLog();
  if (link_log.find("Entry point not found") != std::string::npos) {
    result.messages.push_back(display_path + ": error: entry point `" + entry + "` not found");
    return result;
  }
  glslang::SpvOptions options;
  options.validate = false;  // spirv-val runs separately, with its own messages
  spv::SpvBuildLogger logger;
  glslang::GlslangToSpv(*program.getIntermediate(lang), result.spirv, &logger, &options);
  std::string log = logger.getAllMessages();
  if (!log.empty()) result.messages.push_back(display_path + ": warning: " + log);
  result.ok = !result.spirv.empty();
  return result;
}

}  // namespace toonc

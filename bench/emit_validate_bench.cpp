// toonc micro-benchmarks: emit + in-process validation of one preset, against the single-shader
// floor (glslang + spirv-val + SPIRV-Cross HLSL + glslang again) and against the same work done
// by spawning the glslangValidator / spirv-val / spirv-cross CLIs. Run by hand (not a test):
//
//   build/bench/toonc_bench                 # all benchmarks, then the summary table
//   build/bench/toonc_bench --benchmark_filter=EmitAndValidate
//
// See docs/benchmarks.md for what each benchmark measures and the numbers measured so far.
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <spirv-tools/libspirv.hpp>
#include <spirv_cross/spirv_hlsl.hpp>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "pipeline/pipeline.h"
#include "validate/glslang_compiler.h"
#include "validate/godot_lint.h"
#include "validate/reflection.h"
#include "validate/spirv_validator.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// This thread's CPU time in seconds: the per-piece breakdowns use it, so that other processes
// competing for the cores inflate them less than wall time.
double thread_cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

// CPU time (user + system) of this process's waited-for children, in seconds.
double children_cpu_now() {
  rusage ru{};
  getrusage(RUSAGE_CHILDREN, &ru);
  auto sec = [](const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; };
  return sec(ru.ru_utime) + sec(ru.ru_stime);
}

// The bundled presets measured. (style_presets/toonc.schema.json is the schema, not a preset.)
const char* const kPresets[] = {"study", "anime_cel"};

std::string preset_path(const std::string& name) {
  return std::string(TOONC_SOURCE_DIR) + "/style_presets/" + name + ".json";
}

toonc::BuildOptions options(bool validate) {
  toonc::BuildOptions o;
  o.validate = validate;
  return o;
}

// The GLSL/HLSL shader stages of a build: what gets compiled and validated.
struct StageRef {
  const toonc::EmittedFile* file;
  const toonc::StageResult* stage;
};

std::vector<StageRef> gpu_stages(const toonc::BuildResult& r) {
  std::vector<StageRef> out;
  for (const auto& f : r.files) {
    if (f.language == toonc::Target::Godot || f.kind != "shader") continue;
    for (const auto& s : f.stages) out.push_back({&f, &s});
  }
  return out;
}

// One emit of a preset, without validation, shared by the benchmarks that need its text.
const toonc::BuildResult& emitted(const std::string& preset) {
  static std::map<std::string, toonc::BuildResult> cache;
  auto it = cache.find(preset);
  if (it == cache.end())
    it = cache.emplace(preset, toonc::compile_preset_file(preset_path(preset), options(false))).first;
  return it->second;
}

size_t stage_count(const std::string& preset) { return gpu_stages(emitted(preset)).size(); }

// ---------------------------------------------------------------------------------------------
// 1. plan + emit, no validation.
void BM_EmitOnly(benchmark::State& state, const char* preset) {
  std::string path = preset_path(preset);
  for (auto _ : state) {
    auto r = toonc::compile_preset_file(path, options(false));
    if (!r.preset_ok) {
      state.SkipWithError("preset did not read");
      break;
    }
    benchmark::DoNotOptimize(r.files.data());
  }
}

// 2. The whole in-process pipeline: every target emitted, every GLSL/HLSL stage through glslang,
// spirv-val and SPIRV-Cross reflection, the GLSL/HLSL cross-check, the manifest.
void BM_EmitAndValidate(benchmark::State& state, const char* preset) {
  std::string path = preset_path(preset);
  size_t stages = stage_count(preset);
  for (auto _ : state) {
    auto r = toonc::compile_preset_file(path, options(true));
    if (!r.shaders_ok) {
      state.SkipWithError("the preset did not validate");
      break;
    }
    benchmark::DoNotOptimize(r.files.data());
  }
  state.counters["stages"] = static_cast<double>(stages);
  // Seconds per GLSL/HLSL stage (the console prints e.g. "1.55ms").
  state.counters["per_stage"] = benchmark::Counter(
      static_cast<double>(stages), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// 2b. Where the validation time goes: each stage's pieces timed on their own (the same library
// calls the pipeline makes). Counters are milliseconds per iteration (whole preset).
void BM_ValidateBreakdown(benchmark::State& state, const char* preset) {
  const auto& r = emitted(preset);
  auto stages = gpu_stages(r);
  double glslang_glsl = 0, glslang_hlsl = 0, val = 0, reflect = 0, godot = 0;
  for (auto _ : state) {
    auto tg = thread_cpu_now();
    for (const auto& f : r.files)
      if (f.language == toonc::Target::Godot && f.kind == "shader")
        benchmark::DoNotOptimize(toonc::lint_godot_shader(f.text, f.path).data());
    godot += thread_cpu_now() - tg;
    for (const auto& [f, s] : stages) {
      bool hlsl = f->language == toonc::Target::Hlsl;
      auto t0 = thread_cpu_now();
      auto out = toonc::compile_to_spirv(f->text, hlsl ? toonc::SourceLanguage::Hlsl : toonc::SourceLanguage::Glsl,
                                         toonc::stage_from_name(s->stage), s->entry, f->path);
      (hlsl ? glslang_hlsl : glslang_glsl) += thread_cpu_now() - t0;
      if (!out.ok) {
        state.SkipWithError(("glslang failed: " + f->path).c_str());
        return;
      }
      t0 = thread_cpu_now();
      auto msgs = toonc::validate_spirv(out.spirv, f->path);
      val += thread_cpu_now() - t0;
      t0 = thread_cpu_now();
      auto refl = toonc::reflect_spirv(out.spirv);
      reflect += thread_cpu_now() - t0;
      benchmark::DoNotOptimize(msgs.data());
      benchmark::DoNotOptimize(refl.resources.data());
    }
  }
  auto ms = [](double s) { return benchmark::Counter(s * 1e3, benchmark::Counter::kAvgIterations); };
  state.counters["glslang_glsl_ms"] = ms(glslang_glsl);
  state.counters["glslang_hlsl_ms"] = ms(glslang_hlsl);
  state.counters["spirv_val_ms"] = ms(val);
  state.counters["reflect_ms"] = ms(reflect);
  state.counters["godot_lint_ms"] = ms(godot);
}

// 2c. What-if: the same per-stage work (glslang -> spirv-val -> reflection) with the stages
// spread over state.range(0) threads (1, and hardware_concurrency()). Not what toonc does today;
// it shows what running the independent stages in parallel would buy on this machine.
void BM_ValidateStagesParallel(benchmark::State& state, const char* preset) {
  auto stages = gpu_stages(emitted(preset));
  size_t threads = static_cast<size_t>(state.range(0));
  std::vector<char> ok(stages.size());
  std::vector<double> cpu(threads, 0.0);
  for (auto _ : state) {
    std::vector<std::thread> pool;
    for (size_t t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        double c0 = thread_cpu_now();
        for (size_t i = t; i < stages.size(); i += threads) {
          const auto& [f, s] = stages[i];
          bool hlsl = f->language == toonc::Target::Hlsl;
          auto out = toonc::compile_to_spirv(f->text, hlsl ? toonc::SourceLanguage::Hlsl : toonc::SourceLanguage::Glsl,
                                             toonc::stage_from_name(s->stage), s->entry, f->path);
          ok[i] = out.ok && toonc::validate_spirv(out.spirv, f->path).empty() &&
                  !toonc::reflect_spirv(out.spirv).resources.empty();
        }
        cpu[t] += thread_cpu_now() - c0;
      });
    for (auto& th : pool) th.join();
    for (char v : ok)
      if (!v) {
        state.SkipWithError("a stage failed");
        return;
      }
  }
  state.counters["threads"] = static_cast<double>(threads);
  double total = 0;
  for (double c : cpu) total += c;
  state.counters["worker_cpu_ms"] = benchmark::Counter(total * 1e3, benchmark::Counter::kAvgIterations);
}

// 2d. The floor's shader (study's toon fragment) the way toonc validates it: the GLSL fragment
// stage and the HLSL pixel stage of the toon pass, each glslang -> spirv-val -> reflection.
void BM_ToonFragmentInProcess(benchmark::State& state, const char* preset) {
  std::vector<StageRef> pair;
  for (const auto& ref : gpu_stages(emitted(preset)))
    if (ref.file->pass == toonc::PassKind::Toon && (ref.stage->stage == "fragment" || ref.stage->stage == "pixel"))
      pair.push_back(ref);
  if (pair.size() != 2) {
    state.SkipWithError("expected the toon pass's GLSL fragment and HLSL pixel stages");
    return;
  }
  for (auto _ : state) {
    for (const auto& [f, s] : pair) {
      bool hlsl = f->language == toonc::Target::Hlsl;
      auto out = toonc::compile_to_spirv(f->text, hlsl ? toonc::SourceLanguage::Hlsl : toonc::SourceLanguage::Glsl,
                                         toonc::stage_from_name(s->stage), s->entry, f->path);
      auto msgs = toonc::validate_spirv(out.spirv, f->path);
      if (!out.ok || !msgs.empty()) {
        state.SkipWithError(("did not validate: " + f->path).c_str());
        return;
      }
      auto refl = toonc::reflect_spirv(out.spirv);
      benchmark::DoNotOptimize(refl.resources.data());
    }
  }
}

// 2e. What-if for spirv-val, on the SPIR-V of every GLSL/HLSL stage of the preset:
//   arg 0: as toonc calls it today (a new SpirvTools per module, default options)
//   arg 1: one SpirvTools reused for all modules, default options
//   arg 2: one SpirvTools reused, ValidatorOptions::SetFriendlyNames(false) (ids print as %N)
void BM_SpirvValVariants(benchmark::State& state, const char* preset) {
  std::vector<std::vector<uint32_t>> modules;
  for (const auto& [f, s] : gpu_stages(emitted(preset))) {
    bool hlsl = f->language == toonc::Target::Hlsl;
    auto out = toonc::compile_to_spirv(f->text, hlsl ? toonc::SourceLanguage::Hlsl : toonc::SourceLanguage::Glsl,
                                       toonc::stage_from_name(s->stage), s->entry, f->path);
    if (!out.ok) {
      state.SkipWithError(("glslang failed: " + f->path).c_str());
      return;
    }
    modules.push_back(std::move(out.spirv));
  }
  const int variant = static_cast<int>(state.range(0));
  spvtools::SpirvTools shared(SPV_ENV_VULKAN_1_1);
  spvtools::ValidatorOptions opts;
  opts.SetFriendlyNames(variant != 2);
  for (auto _ : state) {
    for (const auto& m : modules) {
      bool ok = variant == 0 ? toonc::validate_spirv(m, "x").empty() : shared.Validate(m.data(), m.size(), opts);
      if (!ok) {
        state.SkipWithError("spirv-val failed");
        return;
      }
    }
  }
}

// ---------------------------------------------------------------------------------------------
// 3. The single-shader floor: study's GLSL toon fragment shader through glslang, spirv-val,
// SPIRV-Cross to HLSL (shader model 5.0) and that HLSL back through glslang's HLSL front end.
// Written against the libraries directly (not toonc's wrappers), so it stays a fixed reference.
std::optional<std::vector<uint32_t>> raw_glslang(const std::string& source, bool hlsl, EShLanguage lang) {
  glslang::TShader shader(lang);
  const char* text = source.c_str();
  int length = static_cast<int>(source.size());
  shader.setStringsWithLengths(&text, &length, 1);
  shader.setEnvInput(hlsl ? glslang::EShSourceHlsl : glslang::EShSourceGlsl, lang, glslang::EShClientVulkan, 100);
  shader.setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_1);
  shader.setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_3);
  if (hlsl) shader.setEntryPoint("main");
  auto messages = static_cast<EShMessages>(EShMsgSpvRules | EShMsgVulkanRules |
                                           (hlsl ? EShMsgReadHlsl | EShMsgHlslOffsets : 0));
  if (!shader.parse(GetDefaultResources(), hlsl ? 500 : 450, false, messages)) return std::nullopt;
  glslang::TProgram program;
  program.addShader(&shader);
  if (!program.link(messages)) return std::nullopt;
  std::vector<uint32_t> spirv;
  glslang::SpvOptions opts;
  opts.validate = false;
  glslang::GlslangToSpv(*program.getIntermediate(lang), spirv, &opts);
  if (spirv.empty()) return std::nullopt;
  return spirv;
}

void BM_SingleShaderFloor(benchmark::State& state) {
  const toonc::EmittedFile* frag = nullptr;
  for (const auto& f : emitted("study").files)
    if (f.language == toonc::Target::Glsl && f.pass == toonc::PassKind::Toon && f.kind == "shader" &&
        !f.stages.empty() && f.stages[0].stage == "fragment")
      frag = &f;
  if (!frag) {
    state.SkipWithError("no GLSL toon fragment shader in study");
    return;
  }
  double t_glsl = 0, t_val = 0, t_cross = 0, t_hlsl = 0;
  for (auto _ : state) {
    auto t0 = thread_cpu_now();
    auto spirv = raw_glslang(frag->text, false, EShLangFragment);
    t_glsl += thread_cpu_now() - t0;
    if (!spirv) {
      state.SkipWithError("glslang (GLSL) failed");
      break;
    }
    t0 = thread_cpu_now();
    spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_1);
    bool valid = tools.Validate(*spirv);
    t_val += thread_cpu_now() - t0;
    if (!valid) {
      state.SkipWithError("spirv-val failed");
      break;
    }
    t0 = thread_cpu_now();
    spirv_cross::CompilerHLSL cross(*spirv);
    spirv_cross::CompilerHLSL::Options hlsl_opts;
    hlsl_opts.shader_model = 50;
    cross.set_hlsl_options(hlsl_opts);
    std::string hlsl = cross.compile();
    t_cross += thread_cpu_now() - t0;
    t0 = thread_cpu_now();
    auto back = raw_glslang(hlsl, true, EShLangFragment);
    t_hlsl += thread_cpu_now() - t0;
    if (!back) {
      state.SkipWithError("glslang (HLSL from SPIRV-Cross) failed");
      break;
    }
    benchmark::DoNotOptimize(back->data());
  }
  auto ms = [](double s) { return benchmark::Counter(s * 1e3, benchmark::Counter::kAvgIterations); };
  state.counters["glslang_glsl_ms"] = ms(t_glsl);
  state.counters["spirv_val_ms"] = ms(t_val);
  state.counters["spirv_cross_ms"] = ms(t_cross);
  state.counters["glslang_hlsl_ms"] = ms(t_hlsl);
}

// ---------------------------------------------------------------------------------------------
// 4. The CLI route: emit (in process, no validation), write the files to a temp dir, then per
// GLSL/HLSL stage spawn glslangValidator -> spirv-val -> spirv-cross --reflect.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "toonc_bench_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) std::abort();
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

// Runs argv[0] (looked up on PATH) with stdout and stderr to `log`; returns the exit status, or
// -1 when it could not be spawned.
int spawn_wait(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  int rc = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void BM_CliPipeline(benchmark::State& state, const char* preset) {
  std::string path = preset_path(preset);
  TempDir tmp;
  std::string log = (tmp.path / "log.txt").string();
  int processes = 0;
  double t_tool[3] = {0, 0, 0};  // glslangValidator, spirv-val, spirv-cross
  double child_cpu0 = children_cpu_now();
  for (auto _ : state) {
    auto r = toonc::compile_preset_file(path, options(false));
    processes = 0;
    for (const auto& f : r.files) {
      fs::path out = tmp.path / f.path;
      fs::create_directories(out.parent_path());
      std::ofstream(out, std::ios::binary) << f.text;
    }
    int n = 0;
    for (const auto& [f, s] : gpu_stages(r)) {
      std::string src = (tmp.path / f->path).string();
      std::string spv = (tmp.path / ("stage" + std::to_string(n++) + ".spv")).string();
      std::string json = spv + ".json";
      bool hlsl = f->language == toonc::Target::Hlsl;
      std::vector<std::string> compile = {"glslangValidator", "-V", "--target-env", "vulkan1.1",
                                          "-S", s->stage == "vertex" ? "vert" : "frag"};
      if (hlsl) compile.insert(compile.end(), {"-D", "-e", s->entry, "--hlsl-offsets"});
      compile.insert(compile.end(), {"-o", spv, src});
      const std::vector<std::string> cmds[3] = {
          compile,
          {"spirv-val", "--target-env", "vulkan1.1", spv},
          {"spirv-cross", "--reflect", "--output", json, spv}};
      for (int tool = 0; tool < 3; ++tool) {
        const auto& cmd = cmds[tool];
        ++processes;
        auto t0 = Clock::now();
        int rc = spawn_wait(cmd, log);
        t_tool[tool] += seconds_since(t0);
        if (rc != 0) {
          std::string msg = cmd[0] + " " + f->path + " (" + s->stage + ") exited " + std::to_string(rc) + ": " +
                            read_text(log);
          state.SkipWithError(msg.c_str());
          return;
        }
      }
    }
  }
  auto ms = [](double s) { return benchmark::Counter(s * 1e3, benchmark::Counter::kAvgIterations); };
  state.counters["child_cpu_ms"] = ms(children_cpu_now() - child_cpu0);
  state.counters["glslangValidator_ms"] = ms(t_tool[0]);
  state.counters["spirv-val_ms"] = ms(t_tool[1]);
  state.counters["spirv-cross_ms"] = ms(t_tool[2]);
  state.counters["processes"] = processes;
  state.counters["stages"] = static_cast<double>(stage_count(preset));
}

// ---------------------------------------------------------------------------------------------
int hardware_threads() { return static_cast<int>(std::max(2u, std::thread::hardware_concurrency())); }

// Registration. Real (wall) time throughout: the CLI route's work is in child processes.
void register_benchmarks() {
  auto ms = [](benchmark::internal::Benchmark* b) { return b->Unit(benchmark::kMillisecond)->UseRealTime(); };
  // The benchmarks, and the brief's floor.
  for (const char* p : kPresets) {
    std::string name = p;
    ms(benchmark::RegisterBenchmark(("BM_EmitOnly/" + name).c_str(), BM_EmitOnly, p))->MinTime(0.3);
    ms(benchmark::RegisterBenchmark(("BM_EmitAndValidate/" + name).c_str(), BM_EmitAndValidate, p))->MinTime(1.5);
  }
  ms(benchmark::RegisterBenchmark("BM_SingleShaderFloor", BM_SingleShaderFloor))->MinTime(1.5);
  ms(benchmark::RegisterBenchmark("BM_ToonFragmentInProcess/study", BM_ToonFragmentInProcess, "study"))->MinTime(1.0);
  for (const char* p : kPresets)
    ms(benchmark::RegisterBenchmark((std::string("BM_CliPipeline/") + p).c_str(), BM_CliPipeline, p))->Iterations(2);
  // Where the time goes, and what-ifs for the library's owners.
  for (const char* p : kPresets) {
    std::string name = p;
    ms(benchmark::RegisterBenchmark(("BM_ValidateBreakdown/" + name).c_str(), BM_ValidateBreakdown, p))->MinTime(0.5);
    ms(benchmark::RegisterBenchmark(("BM_ValidateStagesParallel/" + name).c_str(), BM_ValidateStagesParallel, p))
        ->ArgName("threads")->Arg(1)->Arg(hardware_threads())->MinTime(0.5);
  }
  benchmark::RegisterBenchmark("BM_SpirvValVariants/study", BM_SpirvValVariants, "study")
      ->ArgName("variant")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(0.3);
}

// Keeps each finished run's time per iteration (seconds) and counters, by benchmark family name.
struct Measured {
  double seconds = 0;      // wall
  double cpu_seconds = 0;  // this process's CPU time
  benchmark::UserCounters counters;
};

// With --benchmark_repetitions the median aggregate is kept, else the (single) run.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  explicit SummaryReporter(OutputOptions opts) : ConsoleReporter(opts) {}
  std::map<std::string, Measured> runs;
  std::map<std::string, bool> from_median;
  void ReportRuns(const std::vector<Run>& reports) override {
    ConsoleReporter::ReportRuns(reports);
    for (const auto& r : reports) {
      if (r.error_occurred || r.iterations == 0) continue;
      std::string name = r.run_name.function_name + (r.run_name.args.empty() ? "" : "/" + r.run_name.args);
      bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      if (r.run_type == Run::RT_Aggregate && !median) continue;
      if (!median && from_median[name]) continue;
      runs[name] = {r.real_accumulated_time / static_cast<double>(r.iterations),
                    r.cpu_accumulated_time / static_cast<double>(r.iterations), r.counters};
      from_median[name] = median;
    }
  }
};

double counter(const Measured& m, const char* name) {
  auto it = m.counters.find(name);
  return it == m.counters.end() ? 0 : it->second.value;
}

void print_summary(const SummaryReporter& rep) {
  auto find = [&](const std::string& name) -> const Measured* {
    auto it = rep.runs.find(name);
    return it == rep.runs.end() ? nullptr : &it->second;
  };
  auto ms = [](const Measured* m) { return m ? m->seconds * 1e3 : 0.0; };
  auto cpu_ms = [](const Measured* m) { return m ? m->cpu_seconds * 1e3 : 0.0; };
  const Measured* floor = find("BM_SingleShaderFloor");
  const Measured* pair = find("BM_ToonFragmentInProcess/study");

  std::printf("\n== toonc summary: in-process pipeline vs CLI pipeline vs single-shader floor (one run) ==\n");
  std::printf("wall = elapsed time; cpu = CPU time "
              "(CLI: this process + its glslangValidator/spirv-val/spirv-cross children)\n");
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3)
    std::printf("%u hardware threads; load average now %.2f %.2f %.2f (other processes inflate wall times)\n\n",
                std::thread::hardware_concurrency(), load[0], load[1], load[2]);
  std::printf("%-10s %6s %8s %15s %17s %13s %13s\n", "preset", "stages", "emit", "in-process", "CLI pipeline",
              "CLI/in-proc", "per stage");
  std::printf("%-10s %6s %8s %15s %17s %13s %13s\n", "", "", "ms", "ms wall (cpu)", "ms wall (cpu)", "wall (cpu)",
              "ms / floor");
  bool all_run = floor && pair;
  double worst_wall = 1e300, worst_cpu = 1e300, worst_floor = 0;
  for (const char* p : kPresets) {
    std::string name = p;
    const Measured* emit = find("BM_EmitOnly/" + name);
    const Measured* inproc = find("BM_EmitAndValidate/" + name);
    const Measured* cli = find("BM_CliPipeline/" + name);
    double stages = static_cast<double>(stage_count(name));
    double cli_cpu = cli ? cpu_ms(cli) + counter(*cli, "child_cpu_ms") : 0;
    std::printf("%-10s %6.0f %8.2f %7.2f (%5.2f) %8.0f (%6.0f)", p, stages, ms(emit), ms(inproc), cpu_ms(inproc),
                ms(cli), cli_cpu);
    if (inproc && cli) {
      double wall = cli->seconds / inproc->seconds, cpu = cli_cpu / cpu_ms(inproc);
      worst_wall = std::min(worst_wall, wall);
      worst_cpu = std::min(worst_cpu, cpu);
      std::printf(" %5.0fx (%4.0fx)", wall, cpu);
    } else {
      all_run = false;
      std::printf(" %13s", "n/a");
    }
    if (inproc && floor) {
      double per_stage = inproc->seconds / stages;
      worst_floor = std::max(worst_floor, per_stage / floor->seconds);
      std::printf(" %5.2f / %.2fx\n", per_stage * 1e3, per_stage / floor->seconds);
    } else {
      all_run = false;
      std::printf(" %13s\n", "n/a");
    }
  }
  if (floor)
    std::printf("\nsingle-shader floor, study toon.frag: "
                "glslang GLSL + spirv-val + SPIRV-Cross HLSL sm50 + glslang HLSL\n"
                "  %.2f ms wall (%.2f cpu) = %.2f + %.2f + %.2f + %.2f ms cpu\n",
                ms(floor), cpu_ms(floor), counter(*floor, "glslang_glsl_ms"), counter(*floor, "spirv_val_ms"),
                counter(*floor, "spirv_cross_ms"), counter(*floor, "glslang_hlsl_ms"));
  if (pair && floor)
    std::printf("same shader in toonc, study toon GLSL fragment + HLSL pixel (each glslang + spirv-val + reflection)\n"
                "  %.2f ms wall (%.2f cpu) = %.2fx floor wall (%.2fx cpu)\n",
                ms(pair), cpu_ms(pair), pair->seconds / floor->seconds, pair->cpu_seconds / floor->cpu_seconds);
  for (const char* p : kPresets) {
    std::string name = p;
    const Measured* b = find("BM_ValidateBreakdown/" + name);
    if (!b) continue;
    double parts[5] = {counter(*b, "glslang_glsl_ms"), counter(*b, "glslang_hlsl_ms"), counter(*b, "spirv_val_ms"),
                       counter(*b, "reflect_ms"), counter(*b, "godot_lint_ms")};
    double sum = parts[0] + parts[1] + parts[2] + parts[3] + parts[4];
    auto pct = [&](double v) { return sum > 0 ? 100 * v / sum : 0; };
    std::printf("\nwhere validation time goes, %s (ms cpu per preset, %% of the parts):\n"
                "  glslang GLSL %.2f (%.0f%%), glslang HLSL %.2f (%.0f%%), spirv-val %.2f (%.0f%%), "
                "reflection %.2f (%.0f%%), Godot lint %.2f (%.0f%%); sum %.2f\n",
                p, parts[0], pct(parts[0]), parts[1], pct(parts[1]), parts[2], pct(parts[2]), parts[3], pct(parts[3]),
                parts[4], pct(parts[4]), sum);
    const Measured* inproc = find("BM_EmitAndValidate/" + name);
    const Measured* emit = find("BM_EmitOnly/" + name);
    if (inproc && emit)
      std::printf("  pipeline %.2f ms cpu = emit %.2f + parts %.2f + rest (messages, cross-check, manifest) %.2f\n",
                  cpu_ms(inproc), cpu_ms(emit), sum, cpu_ms(inproc) - cpu_ms(emit) - sum);
    const Measured* one = find("BM_ValidateStagesParallel/" + name + "/threads:1");
    const Measured* par = find("BM_ValidateStagesParallel/" + name + "/threads:" + std::to_string(hardware_threads()));
    if (one && par)
      std::printf("  what-if: the %.0f GLSL/HLSL stages (no Godot lint) on 1 thread %.2f ms wall, on %d threads %.2f ms"
                  " wall (%.2fx)\n",
                  static_cast<double>(stage_count(name)), ms(one), hardware_threads(), ms(par),
                  one->seconds / par->seconds);
  }
  const Measured* v0 = find("BM_SpirvValVariants/study/variant:0");
  const Measured* v1 = find("BM_SpirvValVariants/study/variant:1");
  const Measured* v2 = find("BM_SpirvValVariants/study/variant:2");
  if (v0 && v1 && v2)
    std::printf("\nspirv-val what-if, study (8 modules, ms cpu): as toonc calls it %.2f; SpirvTools reused %.2f;"
                " reused + friendly names off %.2f (%.0f%% less)\n",
                cpu_ms(v0), cpu_ms(v1), cpu_ms(v2), 100 * (1 - v2->cpu_seconds / v0->cpu_seconds));
  const Measured* cli = find("BM_CliPipeline/study");
  if (cli) {
    double procs = counter(*cli, "processes");
    std::printf("\nCLI route, study: %.0f processes; glslangValidator %.0f + spirv-val %.0f + spirv-cross %.0f ms wall"
                " (%.1f ms per process)\n",
                procs, counter(*cli, "glslangValidator_ms"), counter(*cli, "spirv-val_ms"),
                counter(*cli, "spirv-cross_ms"), procs > 0 ? ms(cli) / procs : 0.0);
  }
  std::printf("\n");
  if (!all_run) {
    std::printf("targets: not all benchmarks ran (filtered or failed); "
                "run without --benchmark_filter for the verdict\n");
    return;
  }
  auto verdict = [](bool ok) { return ok ? "MET" : "MISSED"; };
  double same = pair->seconds / floor->seconds;
  std::printf("target (issue 2)  CLI / in-process >= 20x        worst preset %5.1fx wall (%.1fx cpu)  %s\n", worst_wall,
              worst_cpu, verdict(worst_wall >= 20));
  std::printf("goal             CLI / in-process >= 30x        worst preset %5.1fx wall (%.1fx cpu)  %s\n", worst_wall,
              worst_cpu, verdict(worst_wall >= 30));
  std::printf("goal             per stage <= 1.3x floor        worst preset %5.2fx wall             %s\n", worst_floor,
              verdict(worst_floor <= 1.3));
  std::printf("goal             same shader <= 1.3x floor      study toon   %5.2fx wall             %s\n", same,
              verdict(same <= 1.3));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  glslang::InitializeProcess();  // for the floor's direct glslang calls (reference counted)
  register_benchmarks();
  SummaryReporter reporter(isatty(STDOUT_FILENO) ? benchmark::ConsoleReporter::OO_ColorTabular
                                                : benchmark::ConsoleReporter::OO_Tabular);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  print_summary(reporter);
  benchmark::Shutdown();
  return 0;
}

#include "style/preset_fields.h"

#include <cctype>
#include <stdexcept>

#include "style/field_defaults.h"

namespace toonc {
namespace {

namespace preset_field_docs {
constexpr std::string_view kEnabled = "`false` turns the section off: no code, no uniform, no texture.";
constexpr std::string_view kFeather = "Anti-aliased edge width in pixels; 0 = hard.";
constexpr std::string_view kSourceEnabled = "`false` leaves the source out: no code, no uniform, no texture.";
constexpr std::string_view kSourceWeight =
    "Strength of this source's line, 0..1, combined by `combine`. 0 is refused (use `enabled: false`).";
constexpr std::string_view kSourceTolerance =
    "Per-axis response below which the axis counts as no edge (the study's edge tolerance: drops weak horizontal "
    "or vertical responses before the magnitude).";
constexpr std::string_view kSourceMinMagnitude =
    "Magnitude sqrt(h^2 + v^2) of what is left from which a line is drawn (the study's minimum magnitude).";
constexpr std::string_view kWeightComment =
    "strength of the lines this source draws (combined with the others by the combine rule)";
constexpr std::string_view kToleranceComment = "per-axis {} response below which an axis counts as no edge";
constexpr std::string_view kMinMagnitudeComment = "edge magnitude ({}) from which a line is drawn";
constexpr std::string_view kWeightZero = "`weight` 0 draws nothing; set `enabled` to false to leave the source out";
constexpr std::string_view kMapTexture =
    "Path of a PNG, relative to the preset's file and inside its folder (unless `--allow-outside-paths`); it must "
    "exist and decode, sides 1 to 4096. The bytes are copied to `DIR/<name>/textures/`.";
constexpr std::string_view kMapScale = "Texture-coordinate scale: `uv * scale + offset` (2 tiles the map twice).";
constexpr std::string_view kMapOffset = "Texture-coordinate offset, added after the scale.";
constexpr std::string_view kMapFilter = "`\"linear\"` (bilinear) or `\"nearest\"` (pixel art) texel filtering.";
constexpr std::string_view kMapMipmaps =
    "Sample a mip chain (trilinear), so the map does not shimmer far away. The renderer builds the chain by 2x2 "
    "box filtering; Godot builds its own on import.";
constexpr std::string_view kMapRepeat = "`true`: the map tiles (repeat addressing); `false`: clamped to its edge texels.";
constexpr std::string_view kControlSource =
    "Where this control reads its value: `\"none\"` (off: no code, no uniform), a channel of the control map "
    "(`\"r\"`, `\"g\"`, `\"b\"`, `\"a\"`, needs `texture`), or a channel of the mesh's vertex colors "
    "(`\"vertex.r\"` ... `\"vertex.a\"`; a mesh without colors reads white, docs/shader-interface.md).";
constexpr std::string_view kControlChoices = "none|r|g|b|a|vertex.r|vertex.g|vertex.b|vertex.a";
}  // namespace preset_field_docs

// The rows every map shares: its texture and its sampler state. `P` is the map's path, `N` the
// prefix of its resource and uniform names ("base" gives `base_map`, `base_map_scale_u`).
#define TOONC_MAP_SAMPLER_ROWS(P, N)                                                                              \
  {.path = P "/scale_u", .type = FieldType::Number, .doc = preset_field_docs::kMapScale, .min = -1000, .max = 1000, \
   .number = 1,                                                                                                    \
   .uniform = {.name = N "_map_scale_u", .feature = "maps." N ".uv", .comment = "u scale of " N "_map's texture coordinates", \
               .own_hint = true, .hint_min = 0, .hint_max = 16, .hint_grows = true}},                              \
  {.path = P "/scale_v", .type = FieldType::Number, .doc = preset_field_docs::kMapScale, .min = -1000, .max = 1000, \
   .number = 1,                                                                                                    \
   .uniform = {.name = N "_map_scale_v", .feature = "maps." N ".uv", .comment = "v scale of " N "_map's texture coordinates", \
               .own_hint = true, .hint_min = 0, .hint_max = 16, .hint_grows = true}},                              \
  {.path = P "/offset_u", .type = FieldType::Number, .doc = preset_field_docs::kMapOffset, .min = -1000, .max = 1000, \
   .number = 0,                                                                                                    \
   .uniform = {.name = N "_map_offset_u", .feature = "maps." N ".uv", .comment = "u offset of " N "_map's texture coordinates", \
               .own_hint = true, .hint_min = -1, .hint_max = 1}},                                                  \
  {.path = P "/offset_v", .type = FieldType::Number, .doc = preset_field_docs::kMapOffset, .min = -1000, .max = 1000, \
   .number = 0,                                                                                                    \
   .uniform = {.name = N "_map_offset_v", .feature = "maps." N ".uv", .comment = "v offset of " N "_map's texture coordinates", \
               .own_hint = true, .hint_min = -1, .hint_max = 1}},                                                  \
  {.path = P "/filter", .type = FieldType::Choice, .doc = preset_field_docs::kMapFilter, .text = "linear",          \
   .choices = "linear|nearest", .doc_becomes = "sampler state"},                                                    \
  {.path = P "/mipmaps", .type = FieldType::Boolean, .doc = preset_field_docs::kMapMipmaps, .number = 1,             \
   .doc_becomes = "sampler state"},                                                                                 \
  {.path = P "/repeat", .type = FieldType::Boolean, .doc = preset_field_docs::kMapRepeat, .number = 1,               \
   .doc_becomes = "sampler state"}

#define TOONC_MAP_TEXTURE_ROW(P, N)                                                                               \
  {.path = P "/texture", .type = FieldType::Text, .doc = preset_field_docs::kMapTexture, .required = true,          \
   .required_message = "a map needs `texture`: the path of a PNG beside the preset", .doc_default = "— (required)",  \
   .doc_becomes = "texture `" N "_map`"}

#define TOONC_CONTROL_ROW(KEY, FEATURE, WHAT)                                                                     \
  {.path = "/maps/control/" KEY, .type = FieldType::Choice, .doc = WHAT, .text = "none",                           \
   .choices = preset_field_docs::kControlChoices, .doc_becomes = "feature `" FEATURE "`"}

// Designated initializers leave the other members at their defaults, which is the point.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
// clang-format off
constexpr FieldDef kPresetFields[] = {
    {.path = "", .type = FieldType::Section,
     .doc = "One toon look, compiled by toonc to Godot 4, GLSL and HLSL shaders. Every field is documented in "
            "docs/preset.md. The optional features specular, rim, outline, edges and hatching are off when their "
            "section is absent, and on when it is present unless it says \"enabled\": false; the other sections only "
            "change defaults.",
     .doc_table = true},
    {.path = "/$schema", .type = FieldType::Text,
     .doc = "Path or URL of the JSON Schema, for editor completion. Not opened by toonc, but it must be a string "
            "(`\"$schema\": 5` is an error).",
     .doc_becomes = "nothing"},
    {.path = "/name", .type = FieldType::Text,
     .doc = "Identifier of the look: the output folder `DIR/<name>/` and the header comment of every generated shader.",
     .required = true, .required_message = "the preset has no `name` (an identifier such as \"anime_cel\")",
     .doc_default = "**required**", .doc_becomes = "folder name"},
    {.path = "/description", .type = FieldType::Text, .doc = "Free text for people. Never reaches shader code.",
     .doc_becomes = "nothing"},
    {.path = "/base_color", .type = FieldType::Color, .doc = "The surface's own color (albedo).", .color = {0.8, 0.8, 0.8},
     .uniform = {.name = "base_color", .feature = "base", .comment = "the surface's own color (albedo)"}},
    {.path = "/shade_color", .type = FieldType::Color,
     .doc = "Light multiplier in the unlit band: the color of shadows. Black gives the study's pure-black unlit side; a "
            "cool or warm tint gives painted shadows. It multiplies the albedo, it does not replace it.",
     .color = {0.35, 0.35, 0.45},
     .uniform = {.name = "shade_color", .feature = "base",
                 .comment = "light multiplier in the unlit band: the color of shadows"}},
    {.path = "/ambient_color", .type = FieldType::Color,
     .doc = "Light that reaches every side, times the albedo; lifts the darkest tone. Black adds nothing, so a black "
            "ambient leaves no term and no uniform (feature `ambient`).",
     .color = {0.05, 0.05, 0.07},
     .uniform = {.name = "ambient_color", .feature = "ambient", .comment = "light that reaches every side, times albedo"}},

    {.path = "/diffuse", .type = FieldType::Section, .doc = "How N·L is cut into bands.", .doc_table = true,
     .doc_default = "step at 0.5"},
    {.path = "/diffuse/mode", .type = FieldType::Choice,
     .doc = "`\"step\"`: one edge, lit or unlit. `\"bands\"`: up to 8 edges, each band its own color. `\"curve\"`: any "
            "profile from d to \"litness\", drawn as a curve and baked into a texture.",
     .text = "step", .choices = "step|bands|curve",
     .doc_becomes = "feature `diffuse.step` / `diffuse.bands` / `diffuse.curve`"},
    {.path = "/diffuse/shape", .type = FieldType::Choice,
     .doc = "`\"flat\"`: each band is one flat value (classic cel). `\"graded\"`: the lit value is multiplied by d again, "
            "so the lit band keeps the Lambert gradient (the study's `diffuseIntensity *= litness`). `\"graded\"` is "
            "refused in bands mode (each band has one color).",
     .text = "flat", .choices = "flat|graded",
     .when = {.field = "/diffuse/mode", .values = "step|curve",
              .message = "`shape` \"graded\" applies to the step and curve modes; bands have one color each",
              .only_value = "graded"},
     .doc_becomes = "feature `diffuse.graded` (no uniform)"},
    {.path = "/diffuse/threshold", .type = FieldType::Number,
     .doc = "d **strictly above** which the surface is lit; at or below it takes `shade_color`. Lower = more of the "
            "object lit.",
     .min = 0, .max = 1, .number = 0.5,
     .when = {.field = "/diffuse/mode", .values = "step", .message = "`threshold` is used only when `mode` is \"step\""},
     .uniform = {.name = "band_threshold", .feature = "diffuse.step",
                 .comment = "N.L above which a surface is lit; below it takes shade_color"}},
    {.path = "/diffuse/bands", .type = FieldType::Bands, .doc = "The bands, see below.", .min = 1, .max = 8,
     .when = {.field = "/diffuse/mode", .values = "bands", .message = "`bands` is used only when `mode` is \"bands\""},
     .required = true,
     .required_message = "`bands` mode needs `bands`: an array of 1 to 8 {\"threshold\", \"color\"} objects",
     .doc_table = true, .doc_default = "— (required in bands mode)", .doc_becomes = "`band_<i>_threshold`, `band_<i>_color`"},
    {.path = "/diffuse/bands/*/threshold", .type = FieldType::Number,
     .doc = "d strictly above which this band starts. Thresholds must **increase** strictly from band to band.",
     .min = 0, .max = 1, .number = 0.5, .required = true, .required_message = "band {} has no `threshold`",
     .uniform = {.name = "band_{}_threshold", .feature = "diffuse.bands", .comment = "N.L where band {} starts"},
     .doc_default = "— (required)"},
    {.path = "/diffuse/bands/*/color", .type = FieldType::Color,
     .doc = "Light multiplier inside this band (like `shade_color`: `#ffffff` = fully lit albedo).", .required = true,
     .required_message = "band {} has no `color`",
     .uniform = {.name = "band_{}_color", .feature = "diffuse.bands", .comment = "light multiplier inside band {}"},
     .doc_default = "— (required)"},
    {.path = "/diffuse/curve", .type = FieldType::Section, .doc = "The band curve, see below.",
     .when = {.field = "/diffuse/mode", .values = "curve", .message = "`curve` is used only when `mode` is \"curve\""},
     .required = true,
     .required_message = "`curve` mode needs `curve`: {\"points\": [[x, y], ...], \"log2_remap\", \"lut_size\"}",
     .doc_table = true, .doc_default = "— (required in curve mode)", .doc_becomes = "texture `band_curve`"},
    {.path = "/diffuse/curve/points", .type = FieldType::Points,
     .doc = "The curve from d (x) to litness (y), as `[x, y]` pairs joined by straight lines. x must increase strictly, "
            "the first x must be 0 and the last 1; every x and y in [0, 1]. Plateaus make bands, steep segments make "
            "(soft) edges.",
     .min = 2, .max = 256, .required = true, .required_message = "`points` must be an array of 2 to 256 [x, y] pairs",
     .doc_default = "— (required)"},
    {.path = "/diffuse/curve/log2_remap", .type = FieldType::Boolean,
     .doc = "Apply the study's `clamp(log2(1 + c), 0, 1)` to the sampled value, which lifts the low and middle values "
            "(0.5 → 0.585, 0.6 → 0.678; 0 and 1 stay).",
     .number = 0, .doc_becomes = "feature `diffuse.curve.log2_remap`"},
    {.path = "/diffuse/curve/lut_size", .type = FieldType::Integer, .doc = "Texels in the baked curve texture.",
     .min = 2, .max = 4096, .number = 256},
    {.path = "/diffuse/feather_px", .type = FieldType::Number,
     .doc = "Width of the anti-aliased ramp at each band edge, in **screen pixels** (`min(feather_px * |grad d|, "
            "0.125)`, docs/shading-model.md#feathers). 0 = a hard, aliased edge and no derivative code at all.",
     .min = 0, .max = 16, .number = 1,
     .when = {.field = "/diffuse/mode", .values = "step|bands",
              .message = "`feather_px` applies to the step and bands modes; a curve sets its own softness"},
     .uniform = {.name = "band_feather_px", .feature = "diffuse.feather",
                 .comment = "softness of band edges, in pixels (0 = hard)"},
     .doc_becomes = "(absent when 0)"},

    {.path = "/specular", .type = FieldType::Section, .doc = "Toon highlight.", .doc_table = true,
     .doc_default = "absent = off"},
    {.path = "/specular/enabled", .type = FieldType::Boolean, .doc = preset_field_docs::kEnabled, .number = 1,
     .doc_default = "`true` when the section is present"},
    {.path = "/specular/gloss", .type = FieldType::Number,
     .doc = "Highlight tightness; the Blinn-Phong exponent is **gloss squared** (the study's `pow(x, gloss * gloss)`), so "
            "4 → 16, 8 → 64, 12 → 144. Larger = smaller highlight. 0 is safe (the exponent is kept ≥ 0.001).",
     .min = 0, .max = 1000, .number = 8,
     .uniform = {.name = "specular_gloss", .feature = "specular",
                 .comment = "highlight tightness; the Blinn-Phong exponent is gloss squared", .own_hint = true,
                 .hint_min = 0, .hint_max = 256, .hint_grows = true}},
    {.path = "/specular/threshold", .type = FieldType::Number,
     .doc = "Blinn-Phong value strictly above which the highlight is drawn. Lower = bigger highlight.",
     .min = 0, .max = 1, .number = 0.5,
     .uniform = {.name = "specular_threshold", .feature = "specular",
                 .comment = "Blinn-Phong value above which the highlight is drawn"}},
    {.path = "/specular/strength", .type = FieldType::Number,
     .doc = "Brightness multiplier. 0 leaves the highlight out.", .min = 0, .max = 16, .number = 1,
     .uniform = {.name = "specular_strength", .feature = "specular", .comment = "brightness of the highlight"}},
    {.path = "/specular/color", .type = FieldType::Color, .doc = "Color of the highlight (sRGB).", .color = {1, 1, 1},
     .uniform = {.name = "specular_color", .feature = "specular", .comment = "color of the toon highlight"}},
    {.path = "/specular/feather_px", .type = FieldType::Number, .doc = preset_field_docs::kFeather, .min = 0, .max = 16,
     .number = 1,
     .uniform = {.name = "specular_feather_px", .feature = "specular.feather",
                 .comment = "softness of the highlight's edge, in pixels"},
     .doc_becomes = "(absent when 0)"},

    {.path = "/rim", .type = FieldType::Section, .doc = "Rim light.", .doc_table = true, .doc_default = "absent = off"},
    {.path = "/rim/enabled", .type = FieldType::Boolean, .doc = preset_field_docs::kEnabled, .number = 1,
     .doc_default = "`true` when the section is present"},
    {.path = "/rim/threshold", .type = FieldType::Number,
     .doc = "Rim width: larger = a wider rim (the step edge is `1 - threshold`). 0 = no rim.", .min = 0, .max = 1,
     .number = 0.3,
     .uniform = {.name = "rim_threshold", .feature = "rim", .comment = "rim width: larger values light more of the rim"}},
    {.path = "/rim/spread", .type = FieldType::Number,
     .doc = "How far the rim reaches into the shaded side: the N·L mask's exponent is `1 - spread` (kept ≥ 0.001), so 0 "
            "= the rim is scaled by N·L itself, 1 = almost no masking (the rim still stops where N·L reaches 0).",
     .min = 0, .max = 1, .number = 0.5,
     .uniform = {.name = "rim_spread", .feature = "rim",
                 .comment = "how far the rim reaches toward the shaded side (N.L masking)"}},
    {.path = "/rim/lift", .type = FieldType::Number,
     .doc = "Raises the rim's facing-away term `1 - N·V` by this much before the threshold, so the rim reaches onto "
            "surfaces that face the camera (MToon's rim lift, `parametricRimLiftFactor`). 0 = the study's rim.",
     .min = 0, .max = 1, .number = 0,
     .uniform = {.name = "rim_lift", .feature = "rim",
                 .comment = "added to the rim's 1 - N.V: lifts the rim onto surfaces that face the camera"}},
    {.path = "/rim/strength", .type = FieldType::Number, .doc = "Brightness multiplier. 0 leaves the rim out.", .min = 0,
     .max = 16, .number = 1,
     .uniform = {.name = "rim_strength", .feature = "rim", .comment = "brightness of the rim light"}},
    {.path = "/rim/color", .type = FieldType::Color, .doc = "Rim color (sRGB).", .color = {1, 1, 1},
     .uniform = {.name = "rim_color", .feature = "rim", .comment = "color of the rim light"}},
    {.path = "/rim/shape", .type = FieldType::Choice,
     .doc = "`\"graded\"`: the rim is multiplied by its own value, so it fades toward its inner edge (the study's "
            "`step(...) * rimLight`). `\"flat\"`: a solid band of `strength * color`. Unlike `diffuse.shape`, the "
            "default is graded.",
     .text = "graded", .choices = "flat|graded", .doc_becomes = "feature `rim.graded`"},
    {.path = "/rim/feather_px", .type = FieldType::Number, .doc = preset_field_docs::kFeather, .min = 0, .max = 16,
     .number = 1,
     .uniform = {.name = "rim_feather_px", .feature = "rim.feather", .comment = "softness of the rim's edge, in pixels"},
     .doc_becomes = "(absent when 0)"},

    {.path = "/shadows", .type = FieldType::Section, .doc = "How received (cast) shadows combine with the bands.",
     .doc_table = true, .doc_default = "`\"after\"`"},
    {.path = "/shadows/received", .type = FieldType::Choice,
     .doc = "`\"fold\"`: the shadow factor multiplies d **before** banding, so a cast shadow's edge becomes a cel edge in "
            "`shade_color` like the terminator. `\"after\"`: the shadow multiplies the banded light (and the highlight) "
            "after banding — shadows darken whatever band is there (the study: `diffuse *= ATTENUATION`). `\"none\"`: "
            "received shadows are ignored.",
     .text = "after", .choices = "none|fold|after", .doc_becomes = "feature `shadows.fold` / `shadows.after`"},

    {.path = "/lights", .type = FieldType::Section, .doc = "Several lights; clamping.", .doc_table = true,
     .doc_default = "`per_light`, clamp on"},
    {.path = "/lights/policy", .type = FieldType::Choice,
     .doc = "`\"per_light\"`: each light is banded on its own and the results add up (what Godot's `light()` does). "
            "`\"accumulate\"`: the lights' intensities are summed first (weighted by luminance) and the sum is banded "
            "once, so two lights give one set of bands instead of overlapping ones; the highlight stays per light.",
     .text = "per_light", .choices = "per_light|accumulate", .doc_becomes = "feature `lights.accumulate`"},
    {.path = "/lights/clamp", .type = FieldType::Boolean,
     .doc = "Clamp each light's diffuse and specular contribution to [0, 1], so bright or HDR lights keep flat cel colors "
            "(the study's \"clamp diffuse to prevent emission\").",
     .number = 1, .doc_becomes = "feature `lights.clamp`"},

    {.path = "/outline", .type = FieldType::Section, .doc = "Inverted-hull outline pass.", .doc_table = true,
     .doc_default = "absent = off"},
    {.path = "/outline/enabled", .type = FieldType::Boolean,
     .doc = "`false` turns the outline off (no outline files at all).", .number = 1,
     .doc_default = "`true` when the section is present"},
    {.path = "/outline/unit", .type = FieldType::Choice,
     .doc = "`\"pixels\"`: constant width on screen, in pixels, whatever the distance and aspect ratio. `\"model\"`: the "
            "study's vertex extrusion, in object-space units, so the line thins with distance and scales with the "
            "object.",
     .text = "pixels", .choices = "model|pixels", .doc_becomes = "feature `outline.pixels` / `outline.model`"},
    {.path = "/outline/normals", .type = FieldType::Choice,
     .doc = "Which normals push the hull out. `\"mesh\"`: the mesh's own, so the hull splits open at every hard edge "
            "(a cube's corners show gaps). `\"smoothed\"`: the normals averaged at each position, read from a vertex "
            "attribute (GLSL/HLSL: `smooth_normal` at location 5; Godot: `CUSTOM0.xyz`, which Godot's glTF importer "
            "fills from TEXCOORD_2/3 as `toonc smooth-normals` writes them), so the hull stays closed "
            "(docs/models.md).",
     .text = "mesh", .choices = "mesh|smoothed", .doc_becomes = "feature `outline.smoothed` (none for `mesh`)"},
    {.path = "/outline/width", .type = FieldType::Number, .doc = "Line width: pixels (unit `pixels`) or object units "
     "(unit `model`). 0 leaves the outline pass out.", .min = 0, .max = 64, .number = 2,
     .when = {.field = "/outline/unit", .values = "pixels"}, .variant = true,
     .uniform = {.name = "outline_width", .feature = "outline", .comment = "outline width in screen pixels"}},
    {.path = "/outline/width", .type = FieldType::Number, .doc = "Line width in object units.", .min = 0, .max = 1,
     .number = 2, .when = {.field = "/outline/unit", .values = "model"}, .variant = true,
     .uniform = {.name = "outline_width", .feature = "outline", .comment = "outline width in object units"}},
    {.path = "/outline/color", .type = FieldType::Color, .doc = "Line color (sRGB).", .color = {0, 0, 0},
     .uniform = {.name = "outline_color", .feature = "outline", .comment = "color of the outline"}},
    {.path = "/outline/fade_distance", .type = FieldType::Number,
     .doc = "Beyond this view-space depth the width shrinks in proportion (`width * fade_distance / depth`), so distant "
            "objects do not turn into blobs. 0 = never.",
     .min = 0, .max = 1e6, .number = 0,
     .when = {.field = "/outline/unit", .values = "pixels",
              .message = "`fade_distance` applies only when `unit` is \"pixels\""},
     .uniform = {.name = "outline_fade_distance", .feature = "outline.fade",
                 .comment = "view depth beyond which the outline thins with distance", .own_hint = true,
                 .hint_min = 0, .hint_max = 1000, .hint_grows = true},
     .doc_becomes = "(absent when 0)"},

    {.path = "/edges", .type = FieldType::Section, .doc = "Screen-space edge lines: a post pass over the rendered frame.",
     .doc_table = true, .doc_default = "absent = off"},
    {.path = "/edges/enabled", .type = FieldType::Boolean, .doc = "`false` turns the pass off: no edge files at all.",
     .number = 1, .doc_default = "`true` when present"},
    {.path = "/edges/kernel", .type = FieldType::Choice,
     .doc = "`\"sobel\"`: 3x3 Sobel, horizontal and vertical (8 samples per source). `\"roberts\"`: the 2x2 Roberts "
            "cross, cheaper (4 samples) but noisier and half a pixel off.",
     .text = "sobel", .choices = "sobel|roberts", .doc_becomes = "feature `edges.roberts`"},
    {.path = "/edges/combine", .type = FieldType::Choice,
     .doc = "Several sources into one line: `\"max\"` takes the strongest source's line, `\"sum\"` adds the sources' "
            "weights (capped at 1), so a weak source alone draws a faint line and agreement draws a solid one.",
     .text = "max", .choices = "max|sum", .doc_becomes = "feature `edges.combine_sum`"},
    {.path = "/edges/sources", .type = FieldType::Section,
     .doc = "At least one of `color`, `normal`, `depth` (below). A source present is on unless it says `\"enabled\": "
            "false`; with every source off the preset is refused.",
     .required = true,
     .required_message = "`edges` needs `sources`: an object with at least one of `color`, `normal`, `depth`",
     .doc_default = "— (required)", .doc_becomes = "features `edges.color`, `edges.normal`, `edges.depth`"},
    {.path = "/edges/sources/color", .type = FieldType::Section, .doc = "Edges in the scene color.", .doc_table = true},
    {.path = "/edges/sources/color/enabled", .type = FieldType::Boolean, .doc = preset_field_docs::kSourceEnabled,
     .number = 1},
    {.path = "/edges/sources/color/grayscale", .type = FieldType::Choice,
     .doc = "How the (linear, HDR) scene color becomes one gray value: `lightness` (max + min) / 2, `average` (r + g + "
            "b) / 3, `bt601` 0.299 r + 0.587 g + 0.114 b, `bt709` 0.2126 r + 0.7152 g + 0.0722 b — the study's four. "
            "Only the chosen formula is emitted.",
     .text = "bt709", .choices = "lightness|average|bt601|bt709", .doc_becomes = "features `edges.color.<method>`"},
    {.path = "/edges/sources/color/weight", .type = FieldType::Number, .doc = preset_field_docs::kSourceWeight, .min = 0,
     .max = 1, .number = 1,
     .zero_refused = {.field = "/edges/sources/color/enabled", .values = "true", .message = preset_field_docs::kWeightZero},
     .uniform = {.name = "edge_color_weight", .feature = "edges.color", .comment = preset_field_docs::kWeightComment}},
    {.path = "/edges/sources/color/tolerance", .type = FieldType::Number, .doc = preset_field_docs::kSourceTolerance,
     .min = 0, .max = 16, .number = 0.05,
     .uniform = {.name = "edge_color_tolerance", .feature = "edges.color",
                 .comment = preset_field_docs::kToleranceComment}},
    {.path = "/edges/sources/color/min_magnitude", .type = FieldType::Number,
     .doc = preset_field_docs::kSourceMinMagnitude, .min = 0, .max = 16, .number = 0.4,
     .uniform = {.name = "edge_color_min_magnitude", .feature = "edges.color",
                 .comment = preset_field_docs::kMinMagnitudeComment}},
    {.path = "/edges/sources/normal", .type = FieldType::Section, .doc = "Edges in the view-space normal buffer.",
     .doc_table = true},
    {.path = "/edges/sources/normal/enabled", .type = FieldType::Boolean, .doc = preset_field_docs::kSourceEnabled,
     .number = 1},
    {.path = "/edges/sources/normal/mode", .type = FieldType::Choice,
     .doc = "`per_channel`: the kernel runs on x, y and z of the view-space normal and the three magnitudes are summed "
            "(the study's better result); `gray`: the normal is squashed to the mean of its components first (cheaper, "
            "misses edges whose normals differ with the same mean).",
     .text = "per_channel", .choices = "gray|per_channel", .doc_becomes = "feature `edges.normal.per_channel`"},
    {.path = "/edges/sources/normal/weight", .type = FieldType::Number, .doc = preset_field_docs::kSourceWeight, .min = 0,
     .max = 1, .number = 1,
     .zero_refused = {.field = "/edges/sources/normal/enabled", .values = "true", .message = preset_field_docs::kWeightZero},
     .uniform = {.name = "edge_normal_weight", .feature = "edges.normal", .comment = preset_field_docs::kWeightComment}},
    {.path = "/edges/sources/normal/tolerance", .type = FieldType::Number, .doc = preset_field_docs::kSourceTolerance,
     .min = 0, .max = 32, .number = 0.8,
     .uniform = {.name = "edge_normal_tolerance", .feature = "edges.normal",
                 .comment = preset_field_docs::kToleranceComment}},
    {.path = "/edges/sources/normal/min_magnitude", .type = FieldType::Number,
     .doc = preset_field_docs::kSourceMinMagnitude, .min = 0, .max = 32, .number = 1,
     .uniform = {.name = "edge_normal_min_magnitude", .feature = "edges.normal",
                 .comment = preset_field_docs::kMinMagnitudeComment}},
    {.path = "/edges/sources/depth", .type = FieldType::Section, .doc = "Edges in the linear depth.", .doc_table = true},
    {.path = "/edges/sources/depth/enabled", .type = FieldType::Boolean, .doc = preset_field_docs::kSourceEnabled,
     .number = 1},
    {.path = "/edges/sources/depth/scale_with_depth", .type = FieldType::Boolean,
     .doc = "Divide the response by the pixel's view distance, so `min_magnitude` is relative (0.5 = a step of about an "
            "eighth of the distance) and means the same at 1 m and at 1 km. Off: the response is in view-space units. "
            "The depth is always linearized from the projection first (near/far and reversed-Z aware).",
     .number = 1, .doc_becomes = "feature `edges.depth_scaled`"},
    {.path = "/edges/sources/depth/weight", .type = FieldType::Number, .doc = preset_field_docs::kSourceWeight, .min = 0,
     .max = 1, .number = 1,
     .zero_refused = {.field = "/edges/sources/depth/enabled", .values = "true", .message = preset_field_docs::kWeightZero},
     .uniform = {.name = "edge_depth_weight", .feature = "edges.depth", .comment = preset_field_docs::kWeightComment}},
    {.path = "/edges/sources/depth/tolerance", .type = FieldType::Number, .doc = preset_field_docs::kSourceTolerance,
     .min = 0, .max = 1000, .number = 0,
     .uniform = {.name = "edge_depth_tolerance", .feature = "edges.depth",
                 .comment = preset_field_docs::kToleranceComment}},
    {.path = "/edges/sources/depth/min_magnitude", .type = FieldType::Number,
     .doc = preset_field_docs::kSourceMinMagnitude, .min = 0, .max = 1000, .number = 0.5,
     .uniform = {.name = "edge_depth_min_magnitude", .feature = "edges.depth",
                 .comment = preset_field_docs::kMinMagnitudeComment}},
    {.path = "/edges/grazing_mask", .type = FieldType::Boolean,
     .doc = "Multiplies the depth response by N·V of the pixel (1 facing the camera, 0 edge-on): a floor seen at a low "
            "angle has a steep depth slope of its own and would fill with depth lines; real steps in depth stay far "
            "above the threshold. Needs `sources.depth` (an error otherwise) and reads the normal buffer.",
     .number = 0, .doc_becomes = "feature `edges.grazing_mask`"},
    {.path = "/edges/line", .type = FieldType::Section, .doc = "How the lines are drawn."},
    {.path = "/edges/line/color", .type = FieldType::Color, .doc = "Line color (sRGB).", .color = {0, 0, 0},
     .uniform = {.name = "edge_line_color", .feature = "edges", .comment = "color of the edge lines"}},
    {.path = "/edges/line/opacity", .type = FieldType::Number,
     .doc = "How much the line covers the scene: `mix(scene, line_color, mask * opacity)`. 0 is refused (set `enabled: "
            "false`).",
     .min = 0, .max = 1, .number = 1,
     .zero_refused = {.field = "/edges/enabled", .values = "true",
                      .message = "`opacity` 0 draws no line; set `edges.enabled` to false instead"},
     .uniform = {.name = "edge_opacity", .feature = "edges", .comment = "how much the line covers the scene (1 = solid ink)"}},
    {.path = "/edges/line/thickness_px", .type = FieldType::Integer,
     .doc = "Line width in pixels. Above 1 the one-pixel line mask is dilated with a disc this wide: in GLSL/HLSL a "
            "real second pass (`edges_dilate.frag` / `edges_dilate_ps`, about pi t^2/4 mask reads per pixel); in Godot "
            "one pass that runs the detector at every disc offset (about pi t^2/4 detections per pixel: t = 2: 4, t = "
            "3: 9, t = 8: 52). Either way a thicker line, never a blur.",
     .min = 1, .max = 16, .number = 1,
     .uniform = {.name = "edge_thickness_px", .feature = "edges.dilate",
                 .comment = "line width in pixels: the edge mask is dilated with a disc this wide"},
     .doc_becomes = "(absent at 1), feature `edges.dilate`"},

    {.path = "/hatching", .type = FieldType::Section,
     .doc = "Patterned (hatched) shadows over the toon shading (docs/hatching.md).", .doc_table = true,
     .doc_default = "absent = off"},
    {.path = "/hatching/enabled", .type = FieldType::Boolean, .doc = preset_field_docs::kEnabled, .number = 1,
     .doc_default = "`true` when the section is present"},
    {.path = "/hatching/passes", .type = FieldType::Choice,
     .doc = "layered: a second draw of the geometry, alpha-blended over the toon pass (Godot: the toon material's "
            "`next_pass`, as in the study). folded: the toon shader mixes the ink into its own color, one draw, no "
            "hatch pass (docs/hatching.md#one-pass-folded).",
     .text = "layered", .choices = "layered|folded", .doc_becomes = "feature `hatching.layered` / `hatching.folded`"},
    {.path = "/hatching/space", .type = FieldType::Choice,
     .doc = "screen: tile coordinates from the fragment position (aspect-stable, resolution-independent); object: "
            "triplanar projection of the object-space position (sticks to the object).",
     .text = "screen", .choices = "screen|object", .doc_becomes = "feature `hatching.screen` / `hatching.triplanar`"},
    {.path = "/hatching/scale", .type = FieldType::Number,
     .doc = "One pattern tile: a fraction of the viewport height (screen) or object units (object). 0 is kept at a tiny "
            "positive size: the pattern averages out, never divides by 0.",
     .min = 0, .max = 100, .number = 0.15, .when = {.field = "/hatching/space", .values = "screen"}, .variant = true,
     .uniform = {.name = "hatch_scale", .feature = "hatching",
                 .comment = "size of one pattern tile, as a fraction of the screen height", .own_hint = true,
                 .hint_min = 0, .hint_max = 1, .hint_grows = true}},
    {.path = "/hatching/scale", .type = FieldType::Number, .doc = "One pattern tile in object units.", .min = 0,
     .max = 100, .number = 0.15, .when = {.field = "/hatching/space", .values = "object"}, .variant = true,
     .uniform = {.name = "hatch_scale", .feature = "hatching", .comment = "size of one pattern tile, in object units",
                 .own_hint = true, .hint_min = 0, .hint_max = 1, .hint_grows = true}},
    {.path = "/hatching/rotation_degrees", .type = FieldType::Number,
     .doc = "Pattern rotation, counter-clockwise; 0 emits no rotation code.", .min = -360, .max = 360, .number = 0,
     .uniform = {.name = "hatch_rotation_degrees", .feature = "hatching.rotation",
                 .comment = "pattern rotation, counter-clockwise, in degrees", .own_hint = true, .hint_min = -180,
                 .hint_max = 180}},
    {.path = "/hatching/source", .type = FieldType::Section, .doc = "What the pattern is made of."},
    {.path = "/hatching/source/kind", .type = FieldType::Choice,
     .doc = "R, G, B = three patterns for light, middle, deep shade (the Möbius-style approach the study tried first); a "
            "threshold (gradient) texture whose texels draw once the density exceeds their value (the study's final "
            "approach); or a pattern computed in the shader.",
     .text = "threshold_texture", .choices = "rgb_texture|threshold_texture|procedural"},
    {.path = "/hatching/source/texture", .type = FieldType::Text,
     .doc = "`\"generated\"` (toonc draws the texture) or the path of a PNG, relative to the preset's file and inside its "
            "folder (unless `--allow-outside-paths`); the file must exist and decode.",
     .text = "generated",
     .when = {.field = "/hatching/source/kind", .values = "rgb_texture|threshold_texture",
              .message = "`texture` is used only by the texture kinds; a procedural pattern needs none"}},
    {.path = "/hatching/source/pattern", .type = FieldType::Choice,
     .doc = "The procedural pattern, and the generated texture's strokes.", .text = "lines",
     .choices = "lines|cross_hatch|dots",
     .when = {.field = "/hatching/source/texture", .values = "generated",
              .message = "`pattern` is used only by procedural and generated patterns, not by a PNG file"}},
    {.path = "/hatching/source/texture_size", .type = FieldType::Integer,
     .doc = "Generated textures: the side in texels (a tileable mip chain needs a power of two).", .min = 32, .max = 1024,
     .number = 256,
     .when = {.field = "/hatching/source/kind", .values = "rgb_texture|threshold_texture",
              .message = "`texture_size` is used only by generated textures"},
     .when_also = {.field = "/hatching/source/texture", .values = "generated",
                   .message = "`texture_size` is used only when `texture` is \"generated\""},
     .power_of_two = true},
    {.path = "/hatching/tone", .type = FieldType::Choice,
     .doc = "banded: the shade depth comes from the toon's own bands (step, bands or the clamped curve), as in the "
            "study; continuous: it follows N·L smoothly.",
     .text = "banded", .choices = "banded|continuous",
     .doc_becomes = "feature `hatching.banded` / `hatching.continuous`"},
    {.path = "/hatching/tone_start", .type = FieldType::Number, .doc = "N·L above which no ink is drawn.", .min = 0,
     .max = 1, .number = 0.6,
     .when = {.field = "/hatching/tone", .values = "continuous",
              .message = "`tone_start` applies only when `tone` is \"continuous\""},
     .uniform = {.name = "hatch_tone_start", .feature = "hatching.continuous",
                 .comment = "N.L above which no ink is drawn; below it the density grows smoothly to N.L = -1"}},
    {.path = "/hatching/shadow_color", .type = FieldType::Color, .doc = "Ink color.", .color = {0.08, 0.07, 0.12},
     .uniform = {.name = "hatch_color", .feature = "hatching", .comment = "ink color of the hatch strokes"}},
    {.path = "/hatching/opacity", .type = FieldType::Number, .doc = "Ink alpha in the deepest shade.", .min = 0, .max = 1,
     .number = 1,
     .uniform = {.name = "hatch_opacity", .feature = "hatching", .comment = "stroke opacity in the deepest shade"}},
    {.path = "/hatching/light_shade_opacity", .type = FieldType::Number,
     .doc = "Ink alpha in the lightest shade (less pronounced, as the study wanted).", .min = 0, .max = 1, .number = 0.45,
     .uniform = {.name = "hatch_light_shade_opacity", .feature = "hatching",
                 .comment = "stroke opacity in the lightest shade: lower keeps light shade less pronounced"}},
    {.path = "/hatching/max_density", .type = FieldType::Number,
     .doc = "Ink coverage at depth 1 (the study capped it at 0.9); threshold and procedural sources.", .min = 0, .max = 1,
     .number = 0.6,
     .uniform = {.name = "hatch_max_density", .feature = "hatching",
                 .comment = "the most of a tile the strokes may cover, even in the deepest shade"}},
    {.path = "/hatching/edge_softness", .type = FieldType::Number,
     .doc = "Width of a stroke's soft edge in pattern-value units; 0 emits a hard step.", .min = 0, .max = 0.5,
     .number = 0.04,
     .uniform = {.name = "hatch_edge_softness", .feature = "hatching.soft",
                 .comment = "width of a stroke's soft edge (0 = hard, aliased strokes)"}},

    {.path = "/maps", .type = FieldType::Section,
     .doc = "Texture maps and vertex-color controls (docs/preset.md#maps, the math in docs/shading-model.md#maps). "
            "Every map is optional; an absent map leaves no sampler, no uniform and no code. Meshes supply texture "
            "coordinates, tangents and vertex colors (docs/shader-interface.md).",
     .doc_table = true, .doc_default = "absent = flat colors"},
    {.path = "/maps/base", .type = FieldType::Section,
     .doc = "Albedo texture (sRGB), multiplied by `base_color`; its alpha is what `alpha` cuts.", .doc_table = true,
     .doc_default = "absent = `base_color` alone", .doc_becomes = "feature `maps.base`"},
    TOONC_MAP_TEXTURE_ROW("/maps/base", "base"),
    TOONC_MAP_SAMPLER_ROWS("/maps/base", "base"),
    {.path = "/maps/shade", .type = FieldType::Section,
     .doc = "Shade texture (sRGB), multiplied into `shade_color` and every band color below the top band (UTS3's "
            "shade maps): painted shadows follow the texture while the lit band keeps the base map.",
     .doc_table = true, .doc_default = "absent = flat shade colors", .doc_becomes = "feature `maps.shade`"},
    TOONC_MAP_TEXTURE_ROW("/maps/shade", "shade"),
    TOONC_MAP_SAMPLER_ROWS("/maps/shade", "shade"),
    {.path = "/maps/normal", .type = FieldType::Section,
     .doc = "Tangent-space normal map, MikkTSpace tangents with the OpenGL / glTF / Godot convention (green = +Y = "
            "toward the bitangent `cross(N, T) * tangent.w`). Red and green are read; blue is rebuilt as "
            "`sqrt(1 - x^2 - y^2)` as Godot does. An image without color channels (gray, gray + alpha) is refused.",
     .doc_table = true, .doc_default = "absent = mesh normals", .doc_becomes = "feature `maps.normal`"},
    TOONC_MAP_TEXTURE_ROW("/maps/normal", "normal"),
    {.path = "/maps/normal/strength", .type = FieldType::Number,
     .doc = "0 = the mesh normal, 1 = the map's normal (Godot's `NORMAL_MAP_DEPTH`); above 1 exaggerates.", .min = 0,
     .max = 4, .number = 1,
     .uniform = {.name = "normal_map_strength", .feature = "maps.normal",
                 .comment = "how far the normal map bends the mesh normal (0 = not at all)"}},
    TOONC_MAP_SAMPLER_ROWS("/maps/normal", "normal"),
    {.path = "/maps/control", .type = FieldType::Section,
     .doc = "One RGBA data texture (not sRGB) steering the toon terms, a channel per control (the \"ILM\" / shading "
            "grade idea); each control may read a vertex-color channel instead.",
     .doc_table = true, .doc_default = "absent = no controls", .doc_becomes = "feature `maps.control`"},
    {.path = "/maps/control/texture", .type = FieldType::Text,
     .doc = "The control texture's PNG, as for the other maps. Needed when a control reads `r`, `g`, `b` or `a`; "
            "controls that read only vertex colors need none.",
     .doc_becomes = "texture `control_map`"},
    TOONC_CONTROL_ROW("shading_shift", "controls.shading_shift",
                      "Shading shift: `(value * 2 - 1) * shading_shift_strength` is added to N·L before banding, so "
                      "0.5 changes nothing, darker texels pull the shadow in, lighter ones push it away (UTS3's "
                      "shading grade map, MToon's shading shift texture)."),
    {.path = "/maps/control/shading_shift_strength", .type = FieldType::Number,
     .doc = "How far a shading-shift value of 0 or 1 moves N·L.", .min = 0, .max = 2, .number = 0.5,
     .when = {.field = "/maps/control/shading_shift", .values = "r|g|b|a|vertex.r|vertex.g|vertex.b|vertex.a",
              .message = "`shading_shift_strength` applies only when `shading_shift` reads a channel"},
     .uniform = {.name = "shading_shift_strength", .feature = "controls.shading_shift",
                 .comment = "how far the painted shading shift moves N.L (value 0.5 = no shift)"}},
    TOONC_CONTROL_ROW("specular_mask", "controls.specular_mask",
                      "Specular mask: the highlight is multiplied by the value (0 = no highlight here)."),
    TOONC_CONTROL_ROW("rim_mask", "controls.rim_mask", "Rim mask: the rim light is multiplied by the value."),
    TOONC_MAP_SAMPLER_ROWS("/maps/control", "control"),
    {.path = "/maps/emission", .type = FieldType::Section,
     .doc = "Emission texture (sRGB), times `strength`, added after lighting and never banded (eyes, lamps, glow).",
     .doc_table = true, .doc_default = "absent = no emission", .doc_becomes = "feature `maps.emission`"},
    TOONC_MAP_TEXTURE_ROW("/maps/emission", "emission"),
    {.path = "/maps/emission/strength", .type = FieldType::Number, .doc = "Brightness multiplier of the emission.",
     .min = 0, .max = 16, .number = 1,
     .uniform = {.name = "emission_strength", .feature = "maps.emission", .comment = "brightness of the emission map"}},
    TOONC_MAP_SAMPLER_ROWS("/maps/emission", "emission"),
    {.path = "/maps/alpha", .type = FieldType::Section, .doc = "What the base map's alpha does.", .doc_table = true,
     .doc_default = "opaque"},
    {.path = "/maps/alpha/mode", .type = FieldType::Choice,
     .doc = "`\"opaque\"`: alpha is ignored. `\"cutout\"`: fragments whose base-map alpha is below `threshold` are "
            "discarded, in the toon and the outline pass alike (Godot: `ALPHA_SCISSOR_THRESHOLD`). Needs `maps.base`.",
     .text = "opaque", .choices = "opaque|cutout", .doc_becomes = "feature `maps.alpha.cutout`"},
    {.path = "/maps/alpha/threshold", .type = FieldType::Number, .doc = "Alpha below which a fragment is cut.",
     .min = 0, .max = 1, .number = 0.5,
     .when = {.field = "/maps/alpha/mode", .values = "cutout",
              .message = "`threshold` applies only when `mode` is \"cutout\""},
     .uniform = {.name = "alpha_cutoff", .feature = "maps.alpha.cutout",
                 .comment = "base-map alpha below which the surface is cut away"}},
};
// clang-format on
#pragma GCC diagnostic pop
#undef TOONC_MAP_SAMPLER_ROWS
#undef TOONC_MAP_TEXTURE_ROW
#undef TOONC_CONTROL_ROW

}  // namespace

std::span<const FieldDef> preset_fields() { return kPresetFields; }

const FieldDef& preset_field(std::string_view path) {
  for (const FieldDef& f : kPresetFields)
    if (f.path == path) return f;
  throw std::out_of_range("not a preset field: " + std::string(path));
}

double field_default(std::string_view path) { return preset_field(path).number; }

std::array<double, 3> field_default_color(std::string_view path) { return preset_field(path).color; }

int field_default_choice(std::string_view path) {
  const FieldDef& f = preset_field(path);
  std::vector<std::string_view> choices = split_choices(f.choices);
  for (size_t i = 0; i < choices.size(); ++i)
    if (choices[i] == f.text) return static_cast<int>(i);
  throw std::out_of_range("the default of " + std::string(path) + " is not one of its choices");
}


std::string_view field_key(std::string_view path) { return path.substr(path.rfind('/') + 1); }

std::string_view field_parent(std::string_view path) {
  size_t slash = path.rfind('/');
  return slash == std::string_view::npos ? std::string_view{} : path.substr(0, slash);
}

std::vector<const FieldDef*> child_fields(std::string_view section) {
  std::vector<const FieldDef*> out;
  for (const FieldDef& f : kPresetFields)
    if (!f.path.empty() && field_parent(f.path) == section) out.push_back(&f);
  return out;
}

std::vector<std::string> child_keys(std::string_view section) {
  std::vector<std::string> keys;
  for (const FieldDef* f : child_fields(section)) {
    std::string key(field_key(f->path));
    if (keys.empty() || keys.back() != key) keys.push_back(key);  // variants are adjacent rows
  }
  return keys;
}

std::vector<std::string_view> split_choices(std::string_view choices) {
  std::vector<std::string_view> out;
  for (size_t start = 0; start <= choices.size() && !choices.empty();) {
    size_t end = choices.find('|', start);
    if (end == std::string_view::npos) end = choices.size();
    out.push_back(choices.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

bool is_one_of(std::string_view values, std::string_view value) {
  for (std::string_view v : split_choices(values))
    if (v == value) return true;
  return false;
}

std::string table_path(std::string_view pointer) {
  std::string out;
  size_t start = 0;
  while (start < pointer.size()) {
    size_t end = pointer.find('/', start + 1);
    if (end == std::string_view::npos) end = pointer.size();
    std::string_view part = pointer.substr(start + 1, end - start - 1);
    bool index = !part.empty() && std::isdigit(static_cast<unsigned char>(part[0]));
    out += "/" + (index ? std::string("*") : std::string(part));
    start = end;
  }
  return out;
}

const FieldDef* find_preset_field(std::string_view pointer) {
  std::string path = table_path(pointer);
  for (const FieldDef& f : kPresetFields)
    if (f.path == path) return &f;
  return nullptr;
}

size_t field_order(const FieldDef& f) { return static_cast<size_t>(&f - preset_fields().data()); }

std::string default_text(const FieldDef& f) {
  switch (f.type) {
    case FieldType::Boolean: return f.number != 0 ? "true" : "false";
    case FieldType::Choice:
    case FieldType::Text: return std::string(f.text);
    default: return "";
  }
}

}  // namespace toonc

// The skeleton template language: values, sections, and the errors that keep it strict.
#include <gtest/gtest.h>

#include "emit/template.h"

namespace toonc {
namespace {

TemplateContext context() {
  TemplateContext c;
  c.values["name"] = "toon";
  c.set_flag("on", true);
  c.set_flag("off", false);
  return c;
}

TEST(Template, ValuesAndInlineSections) {
  EXPECT_EQ(render_template("a {{name}}{{#on}} +on{{/on}}{{#off}} +off{{/off}}{{^off}} !off{{/off}}", context(), "t"),
            "a toon +on !off");
}

TEST(Template, StandaloneSectionLinesLeaveNoBlankLines) {
  std::string t = "first\n{{#off}}\nhidden\n{{/off}}\n  {{#on}}\nshown\n  {{/on}}\nlast\n";
  EXPECT_EQ(render_template(t, context(), "t"), "first\nshown\nlast\n");
}

TEST(Template, NestedSections) {
  EXPECT_EQ(render_template("{{#on}}a{{#off}}b{{/off}}c{{/on}}", context(), "t"), "ac");
  EXPECT_EQ(render_template("{{#off}}a{{#on}}b{{/on}}c{{/off}}", context(), "t"), "");
}

TEST(Template, UnknownNamesAndBrokenSectionsThrow) {
  EXPECT_THROW(render_template("{{missing}}", context(), "t"), std::runtime_error);
  EXPECT_THROW(render_template("{{#nope}}x{{/nope}}", context(), "t"), std::runtime_error);
  EXPECT_THROW(render_template("{{#on}}x", context(), "t"), std::runtime_error);
  EXPECT_THROW(render_template("x{{/on}}", context(), "t"), std::runtime_error);
  EXPECT_THROW(render_template("{{#on}}x{{/off}}", context(), "t"), std::runtime_error);
}

TEST(Template, EverySkeletonIsEmbedded) {
  for (const char* path : {"templates/common/toon_helpers.glsl", "templates/common/toon_lighting.glsl",
                           "templates/common/toon_host.glsl", "templates/common/outline_math.glsl",
                           "templates/godot/toon.gdshader", "templates/godot/outline.gdshader",
                           "templates/glsl/toon.vert", "templates/glsl/toon.frag", "templates/glsl/outline.vert",
                           "templates/glsl/outline.frag", "templates/hlsl/toon.hlsl", "templates/hlsl/outline.hlsl"}) {
    EXPECT_FALSE(embedded_file(path).empty()) << path;
  }
  EXPECT_THROW(embedded_file("templates/none"), std::runtime_error);
}

}  // namespace
}  // namespace toonc

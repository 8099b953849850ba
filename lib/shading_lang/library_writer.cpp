#include "shading_lang/library_writer.h"

#include "shading_lang/library_symbols.h"

namespace toonc::shading {

std::string type_name(const Type& t, Language language) {
  if (language == Language::Glsl || t.is_struct()) return glsl_type_name(t);
  int s = static_cast<int>(t.scalar);
  if (language == Language::Hlsl) {
    static const char* kScalar[] = {"void", "bool", "int", "uint", "float"};
    return std::string(kScalar[s]) + (t.size > 1 ? std::to_string(t.size) : "");
  }
  static const char* kScalar[] = {"void", "bool", "i32", "u32", "f32"};
  static const char* kSuffix[] = {"", "<bool>", "i", "u", "f"};
  if (t.size == 1) return kScalar[s];
  return "vec" + std::to_string(t.size) + kSuffix[s];
}

namespace {

class Writer {
 public:
  explicit Writer(const WriterOptions& o) : o_(o), wgsl_(o.language == Language::Wgsl) {}

  std::string library(const Library& lib) {
    std::string out;
    for (const auto& item : lib.items) {
      if (!out.empty()) out += "\n";
      out += std::string(item.blank_lines_before, '\n');
      out += item.function ? function(*item.function) : item.structure ? structure(*item.structure) : item.comment;
    }
    return out;
  }

 private:
  const WriterOptions& o_;
  bool wgsl_;

  std::string type(const Type& t) const { return type_name(t, o_.language); }

  // GLSL and HLSL: `type name;` members and `};`; WGSL: `name: type,` and `}`. A member's comment
  // stays at the column the library put it at (at least one space after the member).
  std::string structure(const StructDecl& d) {
    std::string out = "struct " + d.name + " {\n";
    for (const auto& m : d.members) {
      std::string line = m.name.empty() ? ""
                         : wgsl_        ? m.name + ": " + type(m.type) + ","
                                        : type(m.type) + " " + m.name + ";";
      if (!m.name.empty() && !m.comment.empty()) {
        size_t column = glsl_type_name(m.type).size() + 1 + m.name.size() + 1 + m.comment_lead.size();
        line += std::string(column > line.size() ? column - line.size() : 1, ' ');
      }
      out += "\t" + line + m.comment + "\n";
    }
    return out + (wgsl_ ? "}" : "};");
  }

  std::string function(const Function& f) {
    std::string out;
    std::string copies;  // WGSL: by-value parameters the body assigns, copied to a var
    if (wgsl_) {
      out = "fn " + f.name + "(";
      for (size_t i = 0; i < f.params.size(); ++i) {
        const Param& p = f.params[i];
        bool pointer = p.qualifier == "out" || p.qualifier == "inout";
        std::string name = p.assigned ? p.name + "_in" : p.name;
        out += (i ? ", " : "") + name + ": " + (pointer ? "ptr<function, " + type(p.type) + ">" : type(p.type));
        if (p.assigned) copies += "\tvar " + p.name + " = " + name + ";\n";
      }
      out += ")";
      if (f.return_type.scalar != Scalar::Void) out += " -> " + type(f.return_type);
      out += " {\n";
    } else {
      out = type(f.return_type) + " " + f.name + "(";
      for (size_t i = 0; i < f.params.size(); ++i) {
        const Param& p = f.params[i];
        out += (i ? ", " : "") + (p.qualifier.empty() ? "" : p.qualifier + " ") + type(p.type) + " " + p.name;
      }
      out += ") {\n";
    }
    return out + copies + block(f.body, 1) + "}";
  }

  std::string block(const std::vector<StmtPtr>& body, int depth) {
    std::string out;
    for (const auto& s : body) {
      out += std::string(s->blank_lines_before, '\n');
      out += std::string(depth, '\t') + statement(*s, depth) + "\n";
    }
    return out;
  }

  // One statement, without its indentation and final newline.
  std::string statement(const Stmt& s, int depth) {
    std::string indent(depth, '\t');
    switch (s.kind) {
      case Stmt::Kind::Comment: return s.comment;
      case Stmt::Kind::Return: return s.value ? "return " + expr(*s.value) + ";" : "return;";
      case Stmt::Kind::If: {
        std::string out = "if (" + expr(*s.condition) + ")" + branch(s.body, s.braced, depth);
        if (s.has_else) out += (s.braced || wgsl_ ? " else" : "\n" + indent + "else") + branch(s.else_body, s.else_braced, depth);
        return out;
      }
      case Stmt::Kind::For:
        return "for (" + simple(*s.init) + "; " + expr(*s.condition) + "; " + simple(*s.step) + ") {\n" +
               block(s.body, depth + 1) + indent + "}";
      default: return simple(s) + ";";
    }
  }

  std::string branch(const std::vector<StmtPtr>& body, bool braced, int depth) {
    if (braced) return " {\n" + block(body, depth + 1) + std::string(depth, '\t') + "}";
    std::string one = statement(*body[0], depth);
    return wgsl_ ? " { " + one + " }" : " " + one;  // WGSL braces every branch
  }

  // A declaration, assignment, increment or call, without the `;`.
  std::string simple(const Stmt& s) {
    switch (s.kind) {
      case Stmt::Kind::Decl: {
        std::string init = s.value ? " = " + expr(*s.value) : "";
        if (!wgsl_) return type(s.decl_type) + " " + s.name + init;
        return std::string(s.mutated || !s.value ? "var " : "let ") + s.name + ": " + type(s.decl_type) + init;
      }
      case Stmt::Kind::Assign: return target(*s.target) + " " + s.op + " " + expr(*s.value);
      case Stmt::Kind::Increment:
        // WGSL has only the statement form i++.
        return s.prefix && !wgsl_ ? s.op + target(*s.target) : target(*s.target) + s.op;
      case Stmt::Kind::Call: return expr(*s.value);
      default: return "";
    }
  }

  // An assigned expression: a pointer parameter is written through (`*diffuse += ...`, by name()).
  std::string target(const Expr& e) { return expr(e); }

  static std::string gap(const std::string& line_break, const char* usual) {
    return line_break.empty() ? usual : line_break;
  }

  bool deref(const Expr& e) const { return wgsl_ && e.kind == Expr::Kind::Name && e.symbol == Symbol::OutParam; }

  std::string expr(const Expr& e) {
    switch (e.kind) {
      case Expr::Kind::Literal: return e.text;
      case Expr::Kind::Name: return name(e);
      case Expr::Kind::Paren: return "(" + expr(*e.args[0]) + ")";
      case Expr::Kind::Unary: return e.text + expr(*e.args[0]);
      case Expr::Kind::Member: return postfix_base(*e.args[0]) + "." + e.text;
      case Expr::Kind::Index: return postfix_base(*e.args[0]) + "[" + expr(*e.args[1]) + "]";
      case Expr::Kind::Binary:
        return expr(*e.args[0]) + gap(e.op_break, " ") + e.text + gap(e.args[1]->line_break, " ") + expr(*e.args[1]);
      case Expr::Kind::Ternary: {
        const Expr &c = *e.args[0], &a = *e.args[1], &b = *e.args[2];
        if (wgsl_) return "select(" + expr(b) + ", " + expr(a) + ", " + expr(c) + ")";
        return expr(c) + gap(e.op_break, " ") + "? " + expr(a) + gap(b.line_break, " ") + ": " + expr(b);
      }
      case Expr::Kind::Call: return call(e);
    }
    return "";
  }

  std::string postfix_base(const Expr& base) {
    std::string b = expr(base);
    return deref(base) ? "(" + b + ")" : b;
  }

  std::string name(const Expr& e) {
    if (deref(e)) return "*" + e.text;
    if (e.symbol == Symbol::Global && o_.global_spelling) return o_.global_spelling(e.text, o_.user);
    return e.text;
  }

  std::string call(const Expr& e) {
    std::string callee = e.text;
    const IntrinsicSpec* spec = e.symbol == Symbol::Intrinsic ? find_intrinsic(e.text) : nullptr;
    if (e.symbol == Symbol::Constructor) callee = type(e.type);
    if (spec) callee = o_.language == Language::Hlsl ? spec->hlsl : wgsl_ ? spec->wgsl : spec->name;
    std::string args;
    for (size_t i = 0; i < e.args.size(); ++i) {
      const Expr& a = *e.args[i];
      std::string text = expr(a);
      if (wgsl_ && spec && spec->splat_scalars && e.type.is_vector() && a.type.is_scalar() &&
          !(e.text == "mix" && i == 2))
        text = type(e.type) + "(" + text + ")";
      if (wgsl_ && a.written) text = a.symbol == Symbol::OutParam ? a.text : "&" + a.text;
      args += (i ? "," : "") + gap(a.line_break, i ? " " : "") + text;
    }
    args += e.close_break;
    // HLSL spells a one-argument vector constructor (a splat or a conversion) as a cast.
    if (o_.language == Language::Hlsl && e.symbol == Symbol::Constructor && e.type.is_vector() && e.args.size() == 1)
      return "((" + callee + ")(" + args + "))";
    return callee + "(" + args + ")";
  }

};

}  // namespace

std::string write_library(const Library& library, const WriterOptions& options) {
  Writer w(options);
  return w.library(library);
}

}  // namespace toonc::shading

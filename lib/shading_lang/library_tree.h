// The shading library (templates/common/*.glsl) as a checked language: a small typed tree of
// functions, parameters, locals and expressions, parsed from the GLSL subset the library is
// written in (docs/architecture.md, "The shading library"). The parser (library_parser.h) accepts
// only that subset; the writers (library_writer.h) print the tree in each target's language,
// keeping the library's names, comments, blank lines and line breaks.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace toonc::shading {

enum class Scalar { Void, Bool, Int, Uint, Float, Struct };

// A scalar, a vector of 2..4 (size), a fixed array of them (array > 0; the Frame block's lights), or
// a struct of the library (Scalar::Struct, by name: ToonSurface).
struct Type {
  Scalar scalar = Scalar::Void;
  int size = 1;
  int array = 0;
  std::string struct_name;  // Scalar::Struct only

  bool is_vector() const { return size > 1 && array == 0; }
  bool is_scalar() const { return size == 1 && array == 0 && scalar != Scalar::Void && scalar != Scalar::Struct; }
  bool is_struct() const { return scalar == Scalar::Struct; }
  bool operator==(const Type& o) const {
    return scalar == o.scalar && size == o.size && array == o.array && struct_name == o.struct_name;
  }
  bool operator!=(const Type& o) const { return !(*this == o); }
};

// The library's spelling of a type: "float", "vec3", "ivec2", "void", a struct's name.
std::string glsl_type_name(const Type& t);

// What an identifier names, found by the checker.
enum class Symbol { None, Local, Param, OutParam, Global, LibraryFunction, Hook, Intrinsic, Constructor };

struct Expr;
using ExprPtr = std::unique_ptr<Expr>;

struct Expr {
  enum class Kind { Literal, Name, Call, Member, Index, Unary, Binary, Ternary, Paren };
  Kind kind = Kind::Literal;
  std::string text;            // literal as written, name, callee, swizzle, or operator
  std::vector<ExprPtr> args;   // operands, in source order (Ternary: condition, then, else)
  Type type;                   // filled by the checker
  Symbol symbol = Symbol::None;  // Name and Call
  size_t offset = 0;           // of the first token, in the rendered library text
  // Whitespace before the node's first token (Binary: before its operator, in `op_break`) where it
  // holds a line break; empty where the source had the usual single space or none.
  std::string line_break;
  std::string op_break;
  std::string close_break;     // Call: before its ')'
  bool written = false;        // an argument for an out / inout parameter (WGSL passes &local)
};

struct Stmt;
using StmtPtr = std::unique_ptr<Stmt>;

struct Stmt {
  enum class Kind { Comment, Decl, Assign, Increment, Call, If, For, Return };
  Kind kind = Kind::Comment;
  size_t offset = 0;
  int blank_lines_before = 0;
  std::string comment;         // Comment: the line, `//` included
  Type decl_type;              // Decl
  std::string name;            // Decl: the local's name
  bool mutated = false;        // Decl: assigned later or passed as out / inout (WGSL: var, not let)
  std::string op;              // Assign: "=", "+=", ...; Increment: "++" / "--"
  bool prefix = false;         // Increment: ++i
  ExprPtr target;              // Assign, Increment
  ExprPtr value;               // Decl initializer (may be null), Assign value, Call, Return (may be null)
  ExprPtr condition;           // If, For
  bool braced = true;          // If: `{ }` around the then-branch
  std::vector<StmtPtr> body;   // If then-branch, For body
  bool has_else = false, else_braced = true;
  std::vector<StmtPtr> else_body;
  StmtPtr init, step;          // For
};

struct Param {
  std::string qualifier;  // "", "in", "out", "inout"
  Type type;
  std::string name;
  bool assigned = false;  // a by-value parameter the body assigns (WGSL copies it to a `var`)
  size_t offset = 0;
};

struct Function {
  Type return_type;
  std::string name;
  std::vector<Param> params;
  std::vector<StmtPtr> body;
  size_t offset = 0;
};

// One line of a struct: a member (its type, name and the comment after it on the same line) or a
// comment on its own line (empty `name`).
struct StructMember {
  Type type;
  std::string name;
  std::string comment_lead;  // the whitespace between `;` and the comment, kept for alignment
  std::string comment;       // `//` included; empty when the line has none
};

// A struct the library's functions pass around (ToonSurface: what the maps give one fragment).
// Its members are scalars and vectors: every target lays them out alike.
struct StructDecl {
  std::string name;
  std::vector<StructMember> members;
  size_t offset = 0;
  const StructMember* member(const std::string& name) const;
};

// A top-level item: a comment line, a struct or a function.
struct Item {
  int blank_lines_before = 0;
  std::string comment;                  // when `function` and `structure` are null
  std::unique_ptr<Function> function;
  std::unique_ptr<StructDecl> structure;
};

struct Library {
  std::string file;  // templates/common/<name>.glsl
  std::vector<Item> items;
  const Function* find(const std::string& name) const;
  const StructDecl* find_struct(const std::string& name) const;
};

}  // namespace toonc::shading

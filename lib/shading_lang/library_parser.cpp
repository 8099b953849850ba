#include "shading_lang/library_parser.h"

#include <cctype>
#include <map>
#include <set>

namespace toonc::shading {

const Function* Library::find(const std::string& name) const {
  for (const auto& item : items)
    if (item.function && item.function->name == name) return item.function.get();
  return nullptr;
}

const StructDecl* Library::find_struct(const std::string& name) const {
  for (const auto& item : items)
    if (item.structure && item.structure->name == name) return item.structure.get();
  return nullptr;
}

const StructMember* StructDecl::member(const std::string& member_name) const {
  for (const auto& m : members)
    if (!m.name.empty() && m.name == member_name) return &m;
  return nullptr;
}

namespace {

// ---- tokens ----------------------------------------------------------------------------------

struct Token {
  enum class Kind { Name, Number, Punct, Comment, End } kind = Kind::End;
  std::string text;
  size_t offset = 0;
  std::string lead;  // the whitespace before it
};

bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
int newlines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

class Positions {
 public:
  explicit Positions(const LibrarySource& s) : source_(s) {}
  std::string at(size_t offset) const {
    size_t o = offset;
    if (!source_.origin.empty()) o = offset < source_.origin.size() ? source_.origin[offset] : source_.original.size();
    const std::string& text = source_.origin.empty() ? source_.text : source_.original;
    int line = 1, col = 1;
    for (size_t i = 0; i < o && i < text.size(); ++i) {
      if (text[i] == '\n') ++line, col = 1;
      else ++col;
    }
    return source_.file + ":" + std::to_string(line) + ":" + std::to_string(col);
  }
  [[noreturn]] void fail(size_t offset, const std::string& message) const {
    throw LibraryError(at(offset) + ": error: " + message);
  }

 private:
  const LibrarySource& source_;
};

std::vector<Token> tokenize(const std::string& text, const Positions& pos) {
  static const char* kTwoChar[] = {"++", "--", "+=", "-=", "*=", "/=", "==", "!=", "<=", ">=", "&&", "||", "<<", ">>"};
  std::vector<Token> out;
  size_t i = 0;
  while (true) {
    size_t ws = i;
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\r' || text[i] == '\n')) ++i;
    Token t;
    t.lead = text.substr(ws, i - ws);
    t.offset = i;
    if (i >= text.size()) {
      out.push_back(t);
      return out;
    }
    char c = text[i];
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
      size_t end = text.find('\n', i);
      if (end == std::string::npos) end = text.size();
      t.kind = Token::Kind::Comment;
      t.text = text.substr(i, end - i);
      i = end;
    } else if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      pos.fail(i, "block comments are outside the subset: write `//` lines (every target keeps them as they are)");
    } else if (c == '#') {
      pos.fail(i, "the preprocessor is outside the subset: use {{#feature}} sections");
    } else if (name_start(c)) {
      size_t end = i;
      while (end < text.size() && name_char(text[end])) ++end;
      t.kind = Token::Kind::Name;
      t.text = text.substr(i, end - i);
      i = end;
    } else if (std::isdigit(static_cast<unsigned char>(c)) ||
               (c == '.' && i + 1 < text.size() && std::isdigit(static_cast<unsigned char>(text[i + 1])))) {
      size_t end = i;
      while (end < text.size() && (std::isdigit(static_cast<unsigned char>(text[end])) || text[end] == '.')) ++end;
      if (end < text.size() && (text[end] == 'e' || text[end] == 'E')) {
        ++end;
        if (end < text.size() && (text[end] == '+' || text[end] == '-')) ++end;
        while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end]))) ++end;
      }
      if (end < text.size() && name_char(text[end]))
        pos.fail(end, "number suffixes are outside the subset: write 1.0 for a float, 1 for an int");
      t.kind = Token::Kind::Number;
      t.text = text.substr(i, end - i);
      i = end;
    } else {
      t.kind = Token::Kind::Punct;
      t.text = std::string(1, c);
      for (const char* two : kTwoChar)
        if (text.compare(i, 2, two) == 0) t.text = two;
      i += t.text.size();
    }
    out.push_back(std::move(t));
  }
}

// ---- parser and checker ----------------------------------------------------------------------

struct LocalInfo {
  Type type;
  Symbol symbol = Symbol::Local;
  Stmt* decl = nullptr;    // locals
  Param* param = nullptr;  // parameters
};

struct FunctionSignature {
  Type ret;
  std::vector<Type> params;
  std::vector<bool> writes;  // out / inout
};

const char* scalar_word(Scalar s) {
  switch (s) {
    case Scalar::Bool: return "bool";
    case Scalar::Int: return "int";
    case Scalar::Uint: return "uint";
    case Scalar::Float: return "float";
    case Scalar::Void: return "void";
    case Scalar::Struct: return "struct";
  }
  return "?";
}

std::string describe(const Type& t) {
  if (t.array) return glsl_type_name({t.scalar, t.size, 0}) + "[" + std::to_string(t.array) + "]";
  return glsl_type_name(t);
}

class Parser {
 public:
  Parser(const LibrarySource& source, const std::vector<Global>& globals, const std::vector<const Library*>& earlier)
      : pos_(source), tokens_(tokenize(source.text, pos_)) {
    for (const auto& g : globals) globals_[g.name] = g.type;
    for (const auto& h : skeleton_hooks()) {
      FunctionSignature sig;
      sig.ret = type_from_name(h.return_type);
      for (const char* p : h.params) sig.params.push_back(type_from_name(p)), sig.writes.push_back(false);
      hooks_[h.name] = sig;
    }
    for (const Library* lib : earlier)
      for (const auto& item : lib->items) {
        if (item.function) functions_[item.function->name] = signature(*item.function);
        if (item.structure) structs_[item.structure->name] = item.structure.get();
      }
  }

  Library parse(const std::string& file) {
    Library lib;
    lib.file = file;
    while (peek().kind != Token::Kind::End) {
      Item item;
      // Before the first item every line break is a blank line.
      item.blank_lines_before = lib.items.empty() ? newlines(peek().lead) : blank_lines(peek());
      if (peek().kind == Token::Kind::Comment) {
        item.comment = next().text;
      } else if (is_word("struct")) {
        item.structure = parse_struct();
        structs_[item.structure->name] = item.structure.get();
      } else {
        item.function = parse_function();
        functions_[item.function->name] = signature(*item.function);
      }
      lib.items.push_back(std::move(item));
    }
    return lib;
  }

 private:
  Positions pos_;
  std::vector<Token> tokens_;
  size_t at_ = 0;
  std::map<std::string, Type> globals_;
  std::map<std::string, FunctionSignature> hooks_, functions_;
  std::map<std::string, const StructDecl*> structs_;  // this piece's and the earlier pieces'
  std::vector<std::map<std::string, LocalInfo>> scopes_;
  Type return_type_;

  static FunctionSignature signature(const Function& f) {
    FunctionSignature sig;
    sig.ret = f.return_type;
    for (const auto& p : f.params) {
      sig.params.push_back(p.type);
      sig.writes.push_back(p.qualifier == "out" || p.qualifier == "inout");
    }
    return sig;
  }

  int blank_lines(const Token& t) const {
    int n = newlines(t.lead);
    return n > 1 ? n - 1 : 0;
  }
  static std::string line_break(const Token& t) { return t.lead.find('\n') == std::string::npos ? "" : t.lead; }

  const Token& peek(size_t ahead = 0) const { return tokens_[std::min(at_ + ahead, tokens_.size() - 1)]; }
  const Token& next() {
    const Token& t = peek();
    if (at_ + 1 < tokens_.size()) ++at_;
    return t;
  }
  bool is(const char* punct, size_t ahead = 0) const {
    return peek(ahead).kind == Token::Kind::Punct && peek(ahead).text == punct;
  }
  bool is_word(const char* word) const { return peek().kind == Token::Kind::Name && peek().text == word; }
  [[noreturn]] void fail(const Token& t, const std::string& message) const { pos_.fail(t.offset, message); }
  std::string shown(const Token& t) const { return t.kind == Token::Kind::End ? "the end of the piece" : "`" + t.text + "`"; }
  void expect(const char* punct) {
    if (!is(punct)) fail(peek(), std::string("expected `") + punct + "`, found " + shown(peek()));
    next();
  }
  void no_comment_here() const {
    if (peek().kind == Token::Kind::Comment)
      fail(peek(), "a comment inside a statement is outside the subset: put it on its own line above");
  }

  // A name, checked against the subset's refused words and the targets' reserved words.
  std::string parse_name(const char* what) {
    no_comment_here();
    const Token& t = peek();
    if (t.kind != Token::Kind::Name) fail(t, std::string("expected ") + what + ", found " + shown(t));
    check_word(t);
    if (type_from_name(t.text).size != 0 || structs_.count(t.text)) fail(t, "`" + t.text + "` is a type, not " + what);
    if (reserved_in_a_target(t.text))
      fail(t, "`" + t.text + "` is reserved in WGSL or HLSL: the library cannot use it as a name");
    next();
    return t.text;
  }
  void check_word(const Token& t) const {
    if (t.kind != Token::Kind::Name) return;
    if (const char* why = refused_word(t.text)) fail(t, "`" + t.text + "`: " + why);
  }
  bool at_type() const {
    return peek().kind == Token::Kind::Name && (type_from_name(peek().text).size != 0 || structs_.count(peek().text));
  }
  Type parse_type() {
    check_word(peek());
    if (!at_type())
      fail(peek(), "expected a type of the subset (float, int, bool, vecN, ivecN, a struct above), found " + shown(peek()));
    const Token& t = next();
    if (structs_.count(t.text)) return Type{Scalar::Struct, 1, 0, t.text};
    return type_from_name(t.text);
  }

  // -- structs --
  // `struct Name { type member; ... };`: scalar and vector members, each with an optional comment
  // after it on its line; comment lines between them.
  std::unique_ptr<StructDecl> parse_struct() {
    auto d = std::make_unique<StructDecl>();
    d->offset = next().offset;  // struct
    const Token& name_token = peek();
    d->name = parse_name("a struct name");
    if (structs_.count(d->name) || functions_.count(d->name)) fail(name_token, "`" + d->name + "` is defined twice");
    expect("{");
    while (!is("}")) {
      if (peek().kind == Token::Kind::End) fail(peek(), "unclosed `{`");
      StructMember m;
      if (peek().kind == Token::Kind::Comment) {
        m.comment = next().text;
        d->members.push_back(std::move(m));
        continue;
      }
      const Token& type_token = peek();
      m.type = parse_type();
      if (!m.type.is_scalar() && !m.type.is_vector())
        fail(type_token, "a struct member is a scalar or a vector, not " + describe(m.type));
      const Token& member_token = peek();
      m.name = parse_name("a member name");
      if (d->member(m.name)) fail(member_token, "member `" + m.name + "` is declared twice");
      expect(";");
      if (peek().kind == Token::Kind::Comment && peek().lead.find('\n') == std::string::npos) {
        m.comment_lead = peek().lead;
        m.comment = next().text;
      }
      d->members.push_back(std::move(m));
    }
    next();
    expect(";");
    if (d->members.empty()) fail(name_token, "a struct needs at least one member");
    return d;
  }

  // -- functions --
  std::unique_ptr<Function> parse_function() {
    auto f = std::make_unique<Function>();
    f->offset = peek().offset;
    f->return_type = parse_type();
    const Token& name_token = peek();
    f->name = parse_name("a function name");
    if (functions_.count(f->name)) fail(name_token, "`" + f->name + "` is defined twice (overloads are outside the subset)");
    if (find_intrinsic(f->name)) fail(name_token, "`" + f->name + "` is an intrinsic: pick another name");
    expect("(");
    scopes_.clear();
    scopes_.emplace_back();
    while (!is(")")) {
      Param p;
      p.offset = peek().offset;
      if (is_word("in") || is_word("out") || is_word("inout")) p.qualifier = next().text;
      p.type = parse_type();
      if (p.type.scalar == Scalar::Void) fail(peek(), "a parameter cannot be void");
      const Token& pt = peek();
      p.name = parse_name("a parameter name");
      if (scopes_[0].count(p.name)) fail(pt, "parameter `" + p.name + "` is declared twice");
      f->params.push_back(std::move(p));
      if (!is(")")) expect(",");
    }
    next();
    for (auto& p : f->params) {
      LocalInfo info;
      info.type = p.type;
      info.symbol = p.qualifier == "out" || p.qualifier == "inout" ? Symbol::OutParam : Symbol::Param;
      info.param = &p;
      scopes_[0][p.name] = info;
    }
    return_type_ = f->return_type;
    expect("{");
    f->body = parse_block_body();
    if (f->return_type.scalar != Scalar::Void && !ends_in_return(f->body))
      fail(name_token, "`" + f->name + "` must end in a return statement (WGSL requires one on every path)");
    scopes_.clear();
    return f;
  }

  static bool ends_in_return(const std::vector<StmtPtr>& body) {
    for (auto it = body.rbegin(); it != body.rend(); ++it) {
      if ((*it)->kind == Stmt::Kind::Comment) continue;
      if ((*it)->kind == Stmt::Kind::Return) return true;
      if ((*it)->kind == Stmt::Kind::If && (*it)->has_else) return ends_in_return((*it)->body) && ends_in_return((*it)->else_body);
      return false;
    }
    return false;
  }

  // Statements up to and including the closing `}`.
  std::vector<StmtPtr> parse_block_body() {
    scopes_.emplace_back();
    std::vector<StmtPtr> out;
    while (!is("}")) {
      if (peek().kind == Token::Kind::End) fail(peek(), "unclosed `{`");
      out.push_back(parse_statement());
    }
    next();
    scopes_.pop_back();
    return out;
  }

  StmtPtr parse_statement() {
    auto s = std::make_unique<Stmt>();
    s->blank_lines_before = blank_lines(peek());
    s->offset = peek().offset;
    const Token& first = peek();
    check_word(first);
    if (first.kind == Token::Kind::Comment) {
      if (first.lead.find('\n') == std::string::npos)
        fail(first, "a comment after code on the same line is outside the subset: put it on its own line above");
      s->kind = Stmt::Kind::Comment;
      s->comment = next().text;
    } else if (is("{")) {
      fail(first, "a bare `{ }` block is outside the subset");
    } else if (is_word("if")) {
      parse_if(*s);
    } else if (is_word("for")) {
      parse_for(*s);
    } else if (is_word("return")) {
      next();
      s->kind = Stmt::Kind::Return;
      if (!is(";")) s->value = parse_expr();
      Type t = s->value ? s->value->type : Type{};
      if (t != return_type_)
        fail(first, "this function returns " + describe(return_type_) + ", not " + describe(t));
      expect(";");
    } else {
      parse_simple(*s);
      expect(";");
    }
    return s;
  }

  // A declaration, an assignment, an increment or a call: what may also stand in a for header.
  void parse_simple(Stmt& s) {
    const Token& first = peek();
    if (at_type()) {
      s.kind = Stmt::Kind::Decl;
      s.decl_type = parse_type();
      if (s.decl_type.scalar == Scalar::Void) fail(first, "a local cannot be void");
      const Token& nt = peek();
      s.name = parse_name("a local's name");
      for (const auto& scope : scopes_)
        if (scope.count(s.name)) fail(nt, "`" + s.name + "` is already declared here (shadowing is outside the subset)");
      if (is("=")) {
        next();
        s.value = parse_expr();
        require_type(*s.value, s.decl_type, "`" + s.name + "`'s initializer");
      }
      LocalInfo info;
      info.type = s.decl_type;
      info.decl = &s;
      scopes_.back()[s.name] = info;
      return;
    }
    if (is("++") || is("--")) {
      s.kind = Stmt::Kind::Increment;
      s.op = next().text;
      s.prefix = true;
      s.target = parse_postfix();
      check_assignable(*s.target, true);
      return;
    }
    ExprPtr lhs = parse_postfix();
    lhs->line_break.clear();  // the statement's own line break: the writer indents statements itself
    if (is("++") || is("--")) {
      s.kind = Stmt::Kind::Increment;
      s.op = next().text;
      s.target = std::move(lhs);
      check_assignable(*s.target, true);
      return;
    }
    if (is("=") || is("+=") || is("-=") || is("*=") || is("/=")) {
      s.kind = Stmt::Kind::Assign;
      s.op = next().text;
      s.target = std::move(lhs);
      check_assignable(*s.target, false);
      s.value = parse_expr();
      if (s.op == "=") {
        require_type(*s.value, s.target->type, "the assigned value");
      } else {
        Type result = arithmetic(*s.target, *s.value, s.op.substr(0, 1), first);
        if (result != s.target->type) fail(first, "`" + s.op + "` would change the type of its target");
      }
      return;
    }
    if (lhs->kind != Expr::Kind::Call) fail(first, "a statement must be a declaration, an assignment or a call");
    s.kind = Stmt::Kind::Call;
    s.value = std::move(lhs);
  }

  void parse_if(Stmt& s) {
    s.kind = Stmt::Kind::If;
    next();
    expect("(");
    s.condition = parse_expr();
    require_type(*s.condition, {Scalar::Bool, 1, 0}, "an if condition");
    expect(")");
    s.braced = parse_branch(s.body);
    if (is_word("else")) {
      next();
      s.has_else = true;
      if (is_word("if")) fail(peek(), "`else if` is outside the subset: nest an if inside `else { }`");
      s.else_braced = parse_branch(s.else_body);
    }
  }

  // `{ statements }` or one statement on the same line; true when braced.
  bool parse_branch(std::vector<StmtPtr>& body) {
    if (is("{")) {
      next();
      body = parse_block_body();
      return true;
    }
    if (peek().lead.find('\n') != std::string::npos || is_word("if") || is_word("for"))
      fail(peek(), "an unbraced branch must be one simple statement on the same line");
    scopes_.emplace_back();
    body.push_back(parse_statement());
    scopes_.pop_back();
    return false;
  }

  void parse_for(Stmt& s) {
    s.kind = Stmt::Kind::For;
    const Token& for_token = next();
    expect("(");
    scopes_.emplace_back();
    s.init = std::make_unique<Stmt>();
    s.init->offset = peek().offset;
    parse_simple(*s.init);
    if (s.init->kind != Stmt::Kind::Decl || !s.init->value || s.init->decl_type != Type{Scalar::Int, 1, 0})
      fail(for_token, "a for loop must start by declaring an int counter with its first value");
    expect(";");
    s.condition = parse_expr();
    require_type(*s.condition, {Scalar::Bool, 1, 0}, "a loop condition");
    expect(";");
    s.step = std::make_unique<Stmt>();
    s.step->offset = peek().offset;
    parse_simple(*s.step);
    if (s.step->kind != Stmt::Kind::Increment && s.step->kind != Stmt::Kind::Assign)
      fail(for_token, "a for loop's step must be an increment or an assignment");
    expect(")");
    if (!is("{")) fail(peek(), "a for loop's body must be braced");
    next();
    s.body = parse_block_body();
    scopes_.pop_back();
  }

  // -- assignability and symbols --
  LocalInfo* find_local(const std::string& name) {
    for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
      auto f = it->find(name);
      if (f != it->end()) return &f->second;
    }
    return nullptr;
  }
  static const Expr& root(const Expr& e) {
    const Expr* r = &e;
    while (r->kind == Expr::Kind::Member || r->kind == Expr::Kind::Index) r = r->args[0].get();
    return *r;
  }
  void check_assignable(const Expr& target, bool counter) {
    const Expr& r = root(target);
    if (r.kind != Expr::Kind::Name || (r.symbol != Symbol::Local && r.symbol != Symbol::Param && r.symbol != Symbol::OutParam))
      pos_.fail(target.offset, "only locals and parameters can be assigned");
    if (target.kind == Expr::Kind::Member && target.text.size() > 1 && !target.args[0]->type.is_struct())
      pos_.fail(target.offset, "assigning to a multi-component swizzle is outside the subset (WGSL has none)");
    if (counter && target.type != Type{Scalar::Int, 1, 0}) pos_.fail(target.offset, "only int counters can be incremented");
    mark_written(r);
  }
  void mark_written(const Expr& name) {
    LocalInfo* info = find_local(name.text);
    if (!info) return;
    if (info->decl) info->decl->mutated = true;
    if (info->param && info->symbol == Symbol::Param) info->param->assigned = true;
  }

  // -- expressions --
  void require_type(const Expr& e, const Type& want, const std::string& what) const {
    if (e.type != want) pos_.fail(e.offset, what + " is " + describe(e.type) + ", expected " + describe(want));
  }

  ExprPtr make(Expr::Kind kind, const Token& t) {
    auto e = std::make_unique<Expr>();
    e->kind = kind;
    e->offset = t.offset;
    e->text = t.text;
    e->line_break = line_break(t);
    return e;
  }

  ExprPtr parse_expr() {
    no_comment_here();
    ExprPtr cond = parse_binary(0);
    if (!is("?")) return cond;
    const Token& q = next();
    auto e = make(Expr::Kind::Ternary, q);
    e->offset = cond->offset;
    e->line_break = cond->line_break;
    cond->line_break.clear();
    require_type(*cond, {Scalar::Bool, 1, 0}, "a ternary's condition");
    e->op_break = line_break(q);
    ExprPtr a = parse_expr();
    expect(":");
    ExprPtr b = parse_expr();
    if (a->type != b->type) pos_.fail(b->offset, "the ternary's branches are " + describe(a->type) + " and " + describe(b->type));
    e->type = a->type;
    e->args.push_back(std::move(cond));
    e->args.push_back(std::move(a));
    e->args.push_back(std::move(b));
    return e;
  }

  static int precedence(const std::string& op) {
    static const std::map<std::string, int> kPrec = {{"||", 1}, {"&&", 2}, {"==", 3}, {"!=", 3}, {"<", 4}, {">", 4},
                                                     {"<=", 4}, {">=", 4}, {"+", 5},  {"-", 5},  {"*", 6}, {"/", 6}};
    auto it = kPrec.find(op);
    return it == kPrec.end() ? -1 : it->second;
  }

  ExprPtr parse_binary(int min_prec) {
    ExprPtr lhs = parse_unary();
    while (true) {
      const Token& op = peek();
      if (op.kind == Token::Kind::Punct && (op.text == "%" || op.text == "&" || op.text == "|" || op.text == "^" ||
                                            op.text == "<<" || op.text == ">>"))
        fail(op, "`" + op.text + "` is outside the subset");
      int prec = op.kind == Token::Kind::Punct ? precedence(op.text) : -1;
      if (prec < 0 || prec < min_prec) return lhs;
      next();
      ExprPtr rhs = parse_binary(prec + 1);
      auto e = make(Expr::Kind::Binary, op);
      e->offset = lhs->offset;
      e->line_break = lhs->line_break;
      lhs->line_break.clear();
      e->op_break = line_break(op);
      e->type = binary_type(*lhs, *rhs, op);
      e->args.push_back(std::move(lhs));
      e->args.push_back(std::move(rhs));
      lhs = std::move(e);
    }
  }

  Type binary_type(const Expr& a, const Expr& b, const Token& op) {
    const std::string& o = op.text;
    if (o == "&&" || o == "||") {
      require_type(a, {Scalar::Bool, 1, 0}, "`" + o + "`'s left side");
      require_type(b, {Scalar::Bool, 1, 0}, "`" + o + "`'s right side");
      return {Scalar::Bool, 1, 0};
    }
    if (o == "==" || o == "!=" || o == "<" || o == ">" || o == "<=" || o == ">=") {
      if (!a.type.is_scalar() || a.type != b.type || a.type.scalar == Scalar::Bool)
        fail(op, "`" + o + "` compares two numbers of one type, not " + describe(a.type) + " and " + describe(b.type));
      return {Scalar::Bool, 1, 0};
    }
    return arithmetic(a, b, o, op);
  }

  // + - * / : one scalar type, sizes equal or one side a scalar.
  Type arithmetic(const Expr& a, const Expr& b, const std::string& o, const Token& where) {
    const Type &x = a.type, &y = b.type;
    bool numeric = x.array == 0 && y.array == 0 && (x.is_scalar() || x.is_vector()) && x.scalar != Scalar::Bool;
    if (!numeric || x.scalar != y.scalar || (x.size != y.size && x.size != 1 && y.size != 1))
      fail(where, "`" + o + "` between " + describe(x) + " and " + describe(y) +
                      (x.scalar != y.scalar && numeric ? " (no implicit conversion: write float(i) or 2.0)" : ""));
    return x.size >= y.size ? x : y;
  }

  ExprPtr parse_unary() {
    no_comment_here();
    if (is("-") || is("!") || is("+")) {
      const Token& op = next();
      if (op.text == "+") fail(op, "unary `+` is outside the subset");
      auto e = make(Expr::Kind::Unary, op);
      ExprPtr inner = parse_unary();
      if (op.text == "!") require_type(*inner, {Scalar::Bool, 1, 0}, "`!`'s operand");
      else if (inner->type.scalar == Scalar::Bool || inner->type.scalar == Scalar::Uint || inner->type.array ||
               inner->type.is_struct())
        pos_.fail(inner->offset, "`-` of " + describe(inner->type));
      e->type = inner->type;
      e->args.push_back(std::move(inner));
      return e;
    }
    if (is("++") || is("--")) fail(peek(), "`" + peek().text + "` inside an expression is outside the subset");
    return parse_postfix();
  }

  ExprPtr parse_postfix() {
    ExprPtr e = parse_primary();
    while (true) {
      if (is(".")) {
        next();
        const Token& m = peek();
        if (m.kind != Token::Kind::Name) fail(m, "expected a swizzle or a member after `.`");
        next();
        auto s = make(Expr::Kind::Member, m);
        s->offset = e->offset;
        s->line_break = e->line_break;
        e->line_break.clear();
        s->type = swizzle_type(*e, m);
        s->args.push_back(std::move(e));
        e = std::move(s);
      } else if (is("[")) {
        const Token& b = next();
        ExprPtr index = parse_expr();
        require_type(*index, {Scalar::Int, 1, 0}, "an index");
        expect("]");
        auto s = make(Expr::Kind::Index, b);
        s->offset = e->offset;
        s->line_break = e->line_break;
        e->line_break.clear();
        if (e->type.array) s->type = {e->type.scalar, e->type.size, 0};
        else if (e->type.is_vector()) s->type = {e->type.scalar, 1, 0};
        else fail(b, "indexing " + describe(e->type));
        s->args.push_back(std::move(e));
        s->args.push_back(std::move(index));
        e = std::move(s);
      } else {
        return e;
      }
    }
  }

  Type swizzle_type(const Expr& base, const Token& m) const {
    if (base.type.is_struct()) {
      const StructMember* member = structs_.at(base.type.struct_name)->member(m.text);
      if (!member) fail(m, "`" + m.text + "` is not a member of " + base.type.struct_name);
      return member->type;
    }
    if (!base.type.is_vector()) fail(m, "a swizzle of " + describe(base.type));
    static const char* kSets[] = {"xyzw", "rgba"};
    const std::string& s = m.text;
    if (s.size() > 4) fail(m, "a swizzle has at most 4 components");
    for (const char* set : kSets) {
      std::string letters(set);
      bool ok = true;
      for (char c : s) {
        size_t k = letters.find(c);
        ok = ok && k != std::string::npos && static_cast<int>(k) < base.type.size;
      }
      if (ok) return {base.type.scalar, static_cast<int>(s.size()), 0};
    }
    fail(m, "`" + s + "` is not a swizzle of " + describe(base.type) + " (xyzw or rgba, one set)");
  }

  ExprPtr parse_primary() {
    no_comment_here();
    const Token& t = peek();
    check_word(t);
    if (t.kind == Token::Kind::Number) {
      next();
      auto e = make(Expr::Kind::Literal, t);
      bool is_float = t.text.find_first_of(".eE") != std::string::npos;
      e->type = {is_float ? Scalar::Float : Scalar::Int, 1, 0};
      return e;
    }
    if (is("(")) {
      next();
      auto e = make(Expr::Kind::Paren, t);
      ExprPtr inner = parse_expr();
      expect(")");
      e->type = inner->type;
      e->args.push_back(std::move(inner));
      return e;
    }
    if (t.kind != Token::Kind::Name) fail(t, "expected an expression, found " + shown(t));
    if (t.text == "true" || t.text == "false") {
      next();
      auto e = make(Expr::Kind::Literal, t);
      e->type = {Scalar::Bool, 1, 0};
      return e;
    }
    next();
    if (is("(")) return parse_call(t);
    auto e = make(Expr::Kind::Name, t);
    if (LocalInfo* local = find_local(t.text)) {
      e->symbol = local->symbol;
      e->type = local->type;
    } else if (auto g = globals_.find(t.text); g != globals_.end()) {
      e->symbol = Symbol::Global;
      e->type = g->second;
    } else {
      fail(t, "`" + t.text + "` is not a local, a parameter or a uniform of this plan");
    }
    return e;
  }

  ExprPtr parse_call(const Token& callee) {
    auto e = make(Expr::Kind::Call, callee);
    next();  // (
    while (!is(")")) {
      e->args.push_back(parse_expr());
      if (!is(")")) expect(",");
    }
    e->close_break = line_break(peek());
    next();
    const std::string& name = callee.text;
    Type ctor = type_from_name(name);
    if (ctor.size != 0) {
      e->symbol = Symbol::Constructor;
      e->type = constructor_type(*e, ctor, callee);
    } else if (const IntrinsicSpec* spec = find_intrinsic(name)) {
      e->symbol = Symbol::Intrinsic;
      e->type = intrinsic_type(*e, *spec, callee);
    } else if (auto f = functions_.find(name); f != functions_.end()) {
      e->symbol = Symbol::LibraryFunction;
      e->type = call_type(*e, f->second, callee);
    } else if (auto h = hooks_.find(name); h != hooks_.end()) {
      e->symbol = Symbol::Hook;
      e->type = call_type(*e, h->second, callee);
    } else {
      fail(callee, "`" + name + "` is not a library function defined above, a skeleton hook " +
                       "(lib/shading_lang/library_symbols.cpp) or an intrinsic of the subset");
    }
    return e;
  }

  Type constructor_type(const Expr& call, const Type& t, const Token& where) {
    if (t.scalar == Scalar::Void) fail(where, "`void(...)`");
    int components = 0;
    for (const auto& a : call.args) {
      if (a->type.array || a->type.scalar == Scalar::Void || a->type.is_struct())
        pos_.fail(a->offset, "a constructor argument of type " + describe(a->type));
      if (t.is_vector() && call.args.size() > 1 && a->type.scalar != t.scalar)
        pos_.fail(a->offset, "`" + glsl_type_name(t) + "(...)` takes " + scalar_word(t.scalar) + " components, not " +
                                 describe(a->type) + " (convert it first)");
      components += a->type.size;
    }
    bool single = call.args.size() == 1 && (call.args[0]->type.size == 1 || call.args[0]->type.size == t.size);
    if (!single && components != t.size)
      fail(where, "`" + glsl_type_name(t) + "(...)` needs " + std::to_string(t.size) + " components, got " +
                      std::to_string(components));
    return t;
  }

  Type intrinsic_type(const Expr& call, const IntrinsicSpec& spec, const Token& where) {
    int n = static_cast<int>(call.args.size());
    if (n < spec.min_args || n > spec.max_args)
      fail(where, std::string("`") + spec.name + "` takes " + std::to_string(spec.min_args) + " argument(s), got " +
                      std::to_string(n));
    Type widest = call.args[0]->type;
    for (const auto& a : call.args) {
      const Type& t = a->type;
      bool scalar_ok = t.scalar == Scalar::Float || (spec.ints && t.scalar == Scalar::Int);
      if (t.array || !scalar_ok)
        pos_.fail(a->offset, std::string("`") + spec.name + "` of " + describe(t) + (spec.ints ? "" : " (float types only)"));
      if (t.scalar != widest.scalar) pos_.fail(a->offset, std::string("`") + spec.name + "` mixes int and float arguments");
      if (t.size > 1 && widest.size > 1 && t.size != widest.size)
        pos_.fail(a->offset, std::string("`") + spec.name + "` mixes vector sizes");
      if (t.size > widest.size) widest = t;
    }
    if (std::string(spec.name) == "cross")
      for (const auto& a : call.args)
        if (a->type != Type{Scalar::Float, 3, 0}) pos_.fail(a->offset, "`cross` of " + describe(a->type) + " (vec3 only)");
    if (spec.result == IntrinsicSpec::Result::Float) {
      for (const auto& a : call.args)
        if (a->type != call.args[0]->type) pos_.fail(a->offset, std::string("`") + spec.name + "` of two types");
      return {Scalar::Float, 1, 0};
    }
    return widest;
  }

  Type call_type(Expr& call, const FunctionSignature& sig, const Token& where) {
    if (call.args.size() != sig.params.size())
      fail(where, "`" + call.text + "` takes " + std::to_string(sig.params.size()) + " argument(s), got " +
                      std::to_string(call.args.size()));
    for (size_t i = 0; i < sig.params.size(); ++i) {
      Expr& a = *call.args[i];
      require_type(a, sig.params[i], "argument " + std::to_string(i + 1) + " of `" + call.text + "`");
      if (sig.writes[i]) {
        if (a.kind != Expr::Kind::Name || (a.symbol != Symbol::Local && a.symbol != Symbol::OutParam))
          pos_.fail(a.offset, "an out / inout argument must be a local or an out / inout parameter");
        a.written = true;
        mark_written(a);
      }
    }
    return sig.ret;
  }
};

}  // namespace

Library parse_library(const LibrarySource& source, const std::vector<Global>& globals,
                      const std::vector<const Library*>& earlier) {
  Parser parser(source, globals, earlier);
  return parser.parse(source.file);
}

}  // namespace toonc::shading

#pragma once
// Position-tagged syntax tree of one .scn file, as produced by the X3 grammar (parser.cpp).
// Internal to scn_dsl: only parser.cpp and resolve.cpp include it.
#include <boost/fusion/include/adapt_struct.hpp>
#include <boost/spirit/home/x3/support/ast/variant.hpp>
#include <cstddef>
#include <boost/optional.hpp>
#include <string>
#include <vector>

namespace scn::dsl::ast {
namespace x3 = boost::spirit::x3;

// Byte offset of the node's first token in its file.
struct Located {
  std::size_t offset = 0;
};

struct Ident : Located {
  std::string name;
};
struct StringLit : Located {
  std::string text;
};
// A number with the unit written after it (empty = bare number).
struct Number : Located {
  double value = 0;
  std::string unit;
};
// Dotted name: J1, J1.angle, GC1.trolley.position.
struct Ref : Located {
  std::string head;
  std::vector<std::string> tail;
};

struct Expr;
struct Unary;
struct Call;
struct Vector;

using Operand = x3::variant<Number, Ref, StringLit, x3::forward_ast<Call>, x3::forward_ast<Vector>,
                            x3::forward_ast<Unary>, x3::forward_ast<Expr>>;

// op: "-" (negation), "not", "elapsed".
struct Unary : Located {
  std::string op;
  Operand operand;
};
struct Operation : Located {
  std::string op;  // + - * / < <= > >= == != reaches and or
  Operand operand;
};
// first op1 x1 op2 x2 ...: one precedence level, left-associative.
struct Expr : Located {
  Operand first;
  std::vector<Operation> rest;
};
struct Call : Located {
  std::string name;
  std::vector<Expr> args;
};
// [a, b, c] unit
struct Vector : Located {
  std::vector<Expr> items;
  std::string unit;
};

// key = value; key may be dotted in `init` blocks.
struct Property : Located {
  Ref key;
  Expr value;
};
struct PointDecl : Located {
  Ident name;
  Expr position;
};
struct Block;
using Item = x3::variant<Property, PointDecl, x3::forward_ast<Block>>;
// kind name... { items }: body B { }, joint J { }, force gravity G { }, init { }, ...
struct Block : Located {
  Ident kind;
  std::vector<Ident> names;
  std::vector<Item> items;
};

struct Import : Located {
  std::string file;    // "path.scn" (relative)
  std::string module;  // std.units
};
// param / unit declarations.
struct NamedValue : Located {
  std::string keyword;
  Ident name;
  Expr value;
};
struct TemplateDecl : Located {
  Ident name;
  std::vector<Property> params;
  std::vector<Block> body;
};
struct InstanceDecl : Located {
  Ident name;
  Ident template_name;
  std::vector<Property> args;
};

// Triggers: at <time> | after ID | ID | ( trigger ), combined with & and |.
struct TimeAtom : Located {
  std::string keyword;
  Expr time;
};
struct TriggerExpr;
using TriggerOperand = x3::variant<TimeAtom, Ident, x3::forward_ast<TriggerExpr>>;
struct TriggerOp : Located {
  char op = '&';
  TriggerOperand operand;
};
struct TriggerExpr : Located {
  TriggerOperand first;
  std::vector<TriggerOp> rest;
};

struct StartClause : Located {
  std::string keyword;
  TriggerExpr trigger;
};
// interval <expr> | until <expr>
struct ExprClause : Located {
  std::string keyword;
  Expr value;
};
struct DoClause : Located {
  Ident kind;
  boost::optional<Ref> target;
  std::vector<Property> settings;
};
using Clause = x3::variant<StartClause, ExprClause, DoClause>;

struct ActionDecl : Located {
  Ident id;
  boost::optional<std::string> title;
  std::vector<Clause> clauses;
};
struct GuardDecl : Located {
  Ident id;
  Expr condition;
  boost::optional<Expr> hold;
  std::vector<Ident> interrupts;
};
// stop when <expr>
struct StopDecl : Located {
  std::string keyword;
  Expr condition;
};

// The environment: sea { … } and air { … }. A model is a keyword-argument call,
// `waves = jonswap(hs = 2 m, tp = 8 s)`; a probe names a horizontal point, `probe P1 at (10 m, 0 m)`.
struct ModelCall : Located {
  Ident name;
  std::vector<Property> args;
};
struct ModelSetting : Located {
  Ident key;
  ModelCall call;
};
struct Probe : Located {
  Ident name;
  Expr x;
  Expr y;
};
using EnvItem = x3::variant<Probe, ModelSetting, Property>;
struct EnvBlock : Located {
  std::string kind;  // sea | air
  std::vector<EnvItem> items;
};

using Statement = x3::variant<Import, NamedValue, TemplateDecl, InstanceDecl, ActionDecl, GuardDecl,
                              StopDecl, EnvBlock, Property, Block>;

struct File {
  std::vector<Statement> statements;
};

}  // namespace scn::dsl::ast

BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::Number, value, unit)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::Ref, head, tail)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::Unary, op, operand)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::Operation, op, operand)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::Expr, first, rest)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::Call, name, args)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::Vector, items, unit)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::Property, key, value)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::PointDecl, name, position)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::Block, kind, names, items)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::Import, file, module)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::NamedValue, keyword, name, value)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::TemplateDecl, name, params, body)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::InstanceDecl, name, template_name, args)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::TimeAtom, keyword, time)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::TriggerOp, op, operand)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::TriggerExpr, first, rest)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::StartClause, keyword, trigger)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::ExprClause, keyword, value)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::DoClause, kind, target, settings)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::ActionDecl, id, title, clauses)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::GuardDecl, id, condition, hold, interrupts)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::StopDecl, keyword, condition)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::ModelCall, name, args)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::ModelSetting, key, call)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::Probe, name, x, y)
BOOST_FUSION_ADAPT_STRUCT(scn::dsl::ast::EnvBlock, kind, items)

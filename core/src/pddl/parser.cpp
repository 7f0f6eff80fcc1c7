#include "parser.h"

#include <algorithm>
#include <cstdlib>
#include <set>

#include "refinery/error.h"
#include "sexpr.h"

namespace refinery::pddl::detail {
namespace {

const std::set<std::string>& supportedRequirements() {
  static const std::set<std::string> supported{":strips",
                                               ":typing",
                                               ":negative-preconditions",
                                               ":equality",
                                               ":universal-preconditions",
                                               ":existential-preconditions",
                                               ":quantified-preconditions",
                                               ":disjunctive-preconditions",
                                               ":conditional-effects",
                                               ":adl",
                                               ":action-costs"};
  return supported;
}

/// Reads one file's expressions; keeps the file name for messages.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }
  Location at(const SNode& node) const { return locationOf(node, file_); }
  [[noreturn]] void error(const SNode& node, const std::string& message) const {
    fail(node, file_, message);
  }

  const SNode& expectList(const SNode& node, const std::string& what) const {
    if (!node.is_list) error(node, "expected " + what + ", found '" + node.text + "'");
    return node;
  }
  const std::string& expectName(const SNode& node, const std::string& what) const {
    if (node.is_list) error(node, "expected " + what + ", found a list");
    if (node.text.empty() || node.text[0] == '?' || node.text[0] == ':')
      error(node, "expected " + what + ", found '" + node.text + "'");
    return node.text;
  }
  std::string expectVariable(const SNode& node) const {
    if (node.is_list || node.text.size() < 2 || node.text[0] != '?')
      error(node, "expected a variable (?name)");
    return node.text;
  }

  /// `(define (KIND name) ...)`: checks the frame and returns the name node's list.
  const SNode& defineFrame(const std::vector<SNode>& top, const char* kind) const {
    if (top.empty())
      fail(Location{file_, 1, 1}, std::string("empty file, expected (define (") + kind + " ...))");
    const SNode& def = top.front();
    if (top.size() > 1) error(top[1], "unexpected text after the (define ...) form");
    if (!def.is_list || def.items.empty() || !def.items[0].isSymbol("define"))
      error(def, std::string("expected (define (") + kind + " NAME) ...)");
    if (def.items.size() < 2 || !def.items[1].is_list || def.items[1].items.size() != 2 ||
        !def.items[1].items[0].isSymbol(kind))
      error(def.items.size() < 2 ? def : def.items[1], std::string("expected (") + kind + " NAME)");
    expectName(def.items[1].items[1], std::string(kind) + " name");
    return def;
  }

  /// Reads `a b - t c - (either t1 t2) d` (untyped names get "object").
  std::vector<TypedName> typedList(const std::vector<SNode>& items, std::size_t begin,
                                   bool variables) const {
    std::vector<TypedName> out;
    std::size_t pending = 0;  // names waiting for their type
    for (std::size_t i = begin; i < items.size(); ++i) {
      const SNode& item = items[i];
      if (item.isSymbol("-")) {
        if (i + 1 >= items.size()) error(item, "'-' must be followed by a type");
        if (pending == 0) error(item, "'-' without a name before it");
        TypeRef type = typeRef(items[i + 1]);
        for (std::size_t k = out.size() - pending; k < out.size(); ++k) out[k].type = type;
        pending = 0;
        ++i;
        continue;
      }
      TypedName entry;
      entry.location = at(item);
      entry.name = variables ? expectVariable(item) : expectName(item, "a name");
      out.push_back(entry);
      ++pending;
    }
    return out;
  }

  TypeRef typeRef(const SNode& node) const {
    if (!node.is_list) return TypeRef{expectName(node, "a type")};
    if (node.items.empty() || !node.items[0].isSymbol("either"))
      error(node, "expected a type or (either type ...)");
    TypeRef alternatives;
    for (std::size_t i = 1; i < node.items.size(); ++i)
      alternatives.push_back(expectName(node.items[i], "a type"));
    if (alternatives.empty()) error(node, "(either) needs at least one type");
    return alternatives;
  }

  Atom atom(const SNode& node) const {
    expectList(node, "an atom (predicate args...)");
    if (node.items.empty()) error(node, "empty atom");
    Atom out;
    out.location = at(node);
    out.predicate = expectName(node.items[0], "a predicate name");
    for (std::size_t i = 1; i < node.items.size(); ++i) {
      const SNode& arg = node.items[i];
      if (arg.is_list) error(arg, "expected an object or variable, found a list");
      out.args.push_back(arg.text);
    }
    return out;
  }

  Condition condition(const SNode& node) const {
    Condition out;
    out.location = at(node);
    expectList(node, "a condition");
    if (node.items.empty()) return out;  // () = empty conjunction
    const SNode& head = node.items[0];
    if (head.is_list) error(head, "expected a predicate or connective");
    const std::string& word = head.text;
    auto children = [&](std::size_t expected) {
      if (expected > 0 && node.items.size() != expected + 1)
        error(node, "(" + word + " ...) takes " + std::to_string(expected) + " operand(s)");
      for (std::size_t i = 1; i < node.items.size(); ++i)
        out.children.push_back(condition(node.items[i]));
    };
    if (word == "and") {
      out.kind = Condition::Kind::And;
      children(0);
    } else if (word == "or") {
      out.kind = Condition::Kind::Or;
      children(0);
    } else if (word == "not") {
      out.kind = Condition::Kind::Not;
      children(1);
    } else if (word == "imply") {
      out.kind = Condition::Kind::Imply;
      children(2);
    } else if (word == "forall" || word == "exists") {
      out.kind = word == "forall" ? Condition::Kind::Forall : Condition::Kind::Exists;
      if (node.items.size() != 3) error(node, "expected (" + word + " (?vars) condition)");
      out.variables = typedList(expectList(node.items[1], "a variable list").items, 0, true);
      out.children.push_back(condition(node.items[2]));
    } else if (word == "=") {
      out.kind = Condition::Kind::Equals;
      out.atom = atom(node);
      if (out.atom.args.size() != 2) error(node, "(= a b) takes two terms");
    } else {
      out.kind = Condition::Kind::Atom;
      out.atom = atom(node);
    }
    return out;
  }

  CostExpression costExpression(const SNode& node) const {
    CostExpression out;
    if (!node.is_list) {
      char* end = nullptr;
      out.constant = std::strtod(node.text.c_str(), &end);
      if (node.text.empty() || end == nullptr || *end != '\0')
        error(node, "expected a number or a function term, found '" + node.text + "'");
      if (out.constant < 0) error(node, "action costs must not be negative");
      return out;
    }
    out.is_constant = false;
    out.function = atom(node);
    return out;
  }

  Effect effect(const SNode& node) const {
    Effect out;
    out.location = at(node);
    expectList(node, "an effect");
    if (node.items.empty()) return out;
    const SNode& head = node.items[0];
    if (head.is_list) error(head, "expected a predicate or effect keyword");
    const std::string& word = head.text;
    if (word == "and") {
      for (std::size_t i = 1; i < node.items.size(); ++i)
        out.children.push_back(effect(node.items[i]));
    } else if (word == "not") {
      if (node.items.size() != 2) error(node, "(not atom) takes one atom");
      out.kind = Effect::Kind::Delete;
      out.atom = atom(node.items[1]);
      if (out.atom.predicate == "=") error(node.items[1], "an effect cannot change equality");
    } else if (word == "forall") {
      if (node.items.size() != 3) error(node, "expected (forall (?vars) effect)");
      out.kind = Effect::Kind::Forall;
      out.variables = typedList(expectList(node.items[1], "a variable list").items, 0, true);
      out.children.push_back(effect(node.items[2]));
    } else if (word == "when") {
      if (node.items.size() != 3) error(node, "expected (when condition effect)");
      out.kind = Effect::Kind::When;
      out.condition = condition(node.items[1]);
      out.children.push_back(effect(node.items[2]));
    } else if (word == "increase") {
      if (node.items.size() != 3) error(node, "expected (increase (total-cost) amount)");
      const Atom target = atom(node.items[1]);
      if (target.predicate != "total-cost" || !target.args.empty())
        error(node.items[1],
              "only (increase (total-cost) ...) is supported (:action-costs); "
              "numeric fluents are not");
      out.kind = Effect::Kind::IncreaseCost;
      out.amount = costExpression(node.items[2]);
    } else if (word == "decrease" || word == "assign" || word == "scale-up" ||
               word == "scale-down") {
      error(head, "numeric effect '" + word + "' is not supported (requirement :numeric-fluents)");
    } else if (word == "=" || word == "or" || word == "exists" || word == "imply") {
      error(head, "'" + word + "' is not allowed in an effect");
    } else {
      out.kind = Effect::Kind::Add;
      out.atom = atom(node);
    }
    return out;
  }

  std::vector<std::string> requirements(const SNode& section) const {
    std::vector<std::string> out;
    for (std::size_t i = 1; i < section.items.size(); ++i) {
      const SNode& item = section.items[i];
      if (item.is_list || item.text.empty() || item.text[0] != ':')
        error(item, "expected a requirement such as :strips");
      checkRequirement(item.text, at(item));
      out.push_back(item.text);
    }
    return out;
  }

 private:
  std::string file_;
};

}  // namespace

void checkRequirement(const std::string& requirement, const Location& where) {
  if (supportedRequirements().count(requirement) != 0) return;
  std::string list;
  for (const auto& r : supportedRequirements()) list += (list.empty() ? "" : " ") + r;
  fail(where, "requirement " + requirement + " is not supported (supported: " + list + ")");
}

Domain parseDomain(const std::string& text, const std::string& file) {
  const Reader reader(file);
  const std::vector<SNode> top = readSExpressions(text, file);
  const SNode& def = reader.defineFrame(top, "domain");
  Domain domain;
  domain.file = file;
  domain.name = def.items[1].items[1].text;
  std::set<std::string> seen_sections;
  for (std::size_t i = 2; i < def.items.size(); ++i) {
    const SNode& section =
        reader.expectList(def.items[i], "a domain section such as (:predicates ...)");
    if (section.items.empty() || section.items[0].is_list)
      reader.error(section, "expected a section keyword such as :action");
    const std::string& key = section.items[0].text;
    if (key != ":action" && !seen_sections.insert(key).second)
      reader.error(section.items[0], "section " + key + " appears twice");
    if (key == ":requirements") {
      domain.requirements = reader.requirements(section);
    } else if (key == ":types") {
      for (const TypedName& t : reader.typedList(section.items, 1, false)) {
        if (t.name == "object") continue;
        domain.types.push_back(TypeDeclaration{t.name, t.type});
      }
    } else if (key == ":constants") {
      domain.constants = reader.typedList(section.items, 1, false);
    } else if (key == ":predicates") {
      for (std::size_t k = 1; k < section.items.size(); ++k) {
        const SNode& p = reader.expectList(section.items[k], "a predicate (name ?args)");
        if (p.items.empty()) reader.error(p, "empty predicate declaration");
        Predicate predicate;
        predicate.location = reader.at(p);
        predicate.name = reader.expectName(p.items[0], "a predicate name");
        predicate.parameters = reader.typedList(p.items, 1, true);
        if (domain.findPredicate(predicate.name) != nullptr)
          reader.error(p, "predicate '" + predicate.name + "' is declared twice");
        domain.predicates.push_back(std::move(predicate));
      }
    } else if (key == ":functions") {
      for (std::size_t k = 1; k < section.items.size(); ++k) {
        const SNode& item = section.items[k];
        if (item.isSymbol("-")) {
          if (k + 1 >= section.items.size() || !section.items[k + 1].isSymbol("number"))
            reader.error(item, "only functions of type number are supported");
          ++k;
          continue;
        }
        const SNode& f = reader.expectList(item, "a function (name ?args)");
        if (f.items.empty()) reader.error(f, "empty function declaration");
        Function function;
        function.location = reader.at(f);
        function.name = reader.expectName(f.items[0], "a function name");
        function.parameters = reader.typedList(f.items, 1, true);
        domain.functions.push_back(std::move(function));
      }
    } else if (key == ":action") {
      if (section.items.size() < 2) reader.error(section, "action without a name");
      Action action;
      action.location = reader.at(section);
      action.name = reader.expectName(section.items[1], "an action name");
      if (domain.findAction(action.name) != nullptr)
        reader.error(section.items[1], "action '" + action.name + "' is defined twice");
      for (std::size_t k = 2; k < section.items.size(); k += 2) {
        const SNode& field = section.items[k];
        if (field.is_list || field.text.empty() || field.text[0] != ':')
          reader.error(field, "expected :parameters, :precondition or :effect");
        if (k + 1 >= section.items.size()) reader.error(field, field.text + " without a value");
        const SNode& value = section.items[k + 1];
        if (field.text == ":parameters") {
          action.parameters =
              reader.typedList(reader.expectList(value, "a parameter list").items, 0, true);
        } else if (field.text == ":precondition") {
          action.precondition = reader.condition(value);
        } else if (field.text == ":effect") {
          action.effect = reader.effect(value);
        } else {
          reader.error(field, "unknown action field " + field.text);
        }
      }
      domain.actions.push_back(std::move(action));
    } else if (key == ":derived") {
      reader.error(section.items[0],
                   ":derived predicates are not supported (requirement :derived-predicates)");
    } else if (key == ":durative-action") {
      reader.error(section.items[0],
                   ":durative-action is not supported (requirement :durative-actions)");
    } else if (key == ":constraints") {
      reader.error(section.items[0], ":constraints are not supported (requirement :constraints)");
    } else {
      reader.error(section.items[0], "unknown domain section " + key);
    }
  }
  return domain;
}

Problem parseProblem(const std::string& text, const std::string& file) {
  const Reader reader(file);
  const std::vector<SNode> top = readSExpressions(text, file);
  const SNode& def = reader.defineFrame(top, "problem");
  Problem problem;
  problem.file = file;
  problem.name = def.items[1].items[1].text;
  bool has_goal = false;
  std::set<std::string> seen_sections;
  for (std::size_t i = 2; i < def.items.size(); ++i) {
    const SNode& section = reader.expectList(def.items[i], "a problem section such as (:init ...)");
    if (section.items.empty() || section.items[0].is_list)
      reader.error(section, "expected a section keyword such as :objects");
    const std::string& key = section.items[0].text;
    if (!seen_sections.insert(key).second)
      reader.error(section.items[0], "section " + key + " appears twice");
    if (key == ":domain") {
      if (section.items.size() != 2) reader.error(section, "expected (:domain NAME)");
      problem.domain_name = reader.expectName(section.items[1], "a domain name");
    } else if (key == ":requirements") {
      problem.requirements = reader.requirements(section);
    } else if (key == ":objects") {
      problem.objects = reader.typedList(section.items, 1, false);
    } else if (key == ":init") {
      for (std::size_t k = 1; k < section.items.size(); ++k) {
        const SNode& fact = reader.expectList(section.items[k], "an initial fact");
        if (!fact.items.empty() && fact.items[0].isSymbol("=")) {
          if (fact.items.size() != 3) reader.error(fact, "expected (= (function args) number)");
          FunctionValue value;
          value.term = reader.atom(fact.items[1]);
          const CostExpression number = reader.costExpression(fact.items[2]);
          if (!number.is_constant) reader.error(fact.items[2], "expected a number");
          value.value = number.constant;
          problem.function_values.push_back(std::move(value));
          continue;
        }
        if (!fact.items.empty() && fact.items[0].isSymbol("not")) continue;  // closed world
        Atom atom = reader.atom(fact);
        for (std::size_t a = 0; a < atom.args.size(); ++a)
          if (!atom.args[a].empty() && atom.args[a][0] == '?')
            reader.error(fact.items[a + 1], "variables are not allowed in :init");
        problem.init.push_back(std::move(atom));
      }
    } else if (key == ":goal") {
      if (section.items.size() != 2) reader.error(section, "expected (:goal condition)");
      problem.goal = reader.condition(section.items[1]);
      has_goal = true;
    } else if (key == ":metric") {
      if (section.items.size() != 3 || !section.items[1].isSymbol("minimize") ||
          !section.items[2].is_list || section.items[2].items.size() != 1 ||
          !section.items[2].items[0].isSymbol("total-cost"))
        reader.error(section, "only (:metric minimize (total-cost)) is supported");
      problem.minimize_total_cost = true;
    } else {
      reader.error(section.items[0], "unknown problem section " + key);
    }
  }
  if (!has_goal) reader.error(def, "the problem has no (:goal ...)");
  return problem;
}

Atom parseAtomText(const std::string& text, const std::string& file) {
  const Reader reader(file);
  const std::vector<SNode> top = readSExpressions(text, file);
  if (top.size() != 1) fail(Location{file, 1, 1}, "expected one atom such as (on a b)");
  Atom atom = reader.atom(top.front());
  return atom;
}

}  // namespace refinery::pddl::detail

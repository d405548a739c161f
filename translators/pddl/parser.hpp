#pragma once
/// @file
/// The PDDL parser: domain and problem text to the lifted AST (translators/pddl/ast.hpp).
///
/// Supported: :strips :typing :negative-preconditions :disjunctive-preconditions :equality
/// :existential-preconditions :universal-preconditions :quantified-preconditions
/// :conditional-effects :adl :derived-predicates :action-costs. Requirements are hints, not a
/// gate. Sections may come in any order. Every error is an InputError naming file, line and
/// column; constructs outside the subset (numeric fluents beyond total-cost, durative
/// actions, preferences, constraints) raise InputError with ExitCode::kUnsupported.

#include <string>

#include "translators/pddl/ast.hpp"

namespace corvid::pddl {

/// Parses and checks a domain (see checkDomain). `file` names the text in error messages.
Domain parseDomain(const std::string& text, const std::string& file);

/// Parses a problem; only its syntax is checked, use checkProblem against the domain.
Problem parseProblem(const std::string& text, const std::string& file);

/// Reads and parses a domain file.
Domain parseDomainFile(const std::string& path);

/// Reads, parses and checks a problem file against `domain`.
Problem parseProblemFile(const std::string& path, const Domain& domain);

/// Semantic checks of a domain: declared types, predicates, functions, constants and
/// variables; arities; duplicate definitions; constants' types against predicate parameters;
/// effects only on non-derived predicates. Called by parseDomain.
void checkDomain(const Domain& domain);

/// Semantic checks of a problem against its domain: the domain name, object types,
/// duplicate objects, init atoms and function values, goal.
void checkProblem(const Domain& domain, const Problem& problem);

}  // namespace corvid::pddl

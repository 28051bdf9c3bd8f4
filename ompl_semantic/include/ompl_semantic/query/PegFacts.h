#pragma once

#include "ompl_semantic/environment/Environment.h"
#include "ompl_semantic/ontology_rules/KnowledgeBase.h"

namespace ompl_semantic
{
    /** \brief The facts of the declared and detected pegs of the scene's parts (knowledge/envon.yaml): for peg G of
        part O, keyed by the symbol O_G, has_peg(O, O_G), peg_of(O_G, O), instance_of(O_G, PegFeature), has_shape,
        section_width, peg_length, has_pointing_direction (world) and on_shoulder when the part is wider behind it.
        The rules' mating_shape(O, S) then takes the part's shape from its pegs (knowledge/mapping.yaml).
        \throws InputError at the part when O_G is already the name of a body or a place. */
    void emitPegFacts(const Environment &env, datalog::KnowledgeBase &kb);

    /** \brief The symbol of peg \a peg of part \a part in the facts: PART_PEG. */
    std::string pegSymbol(const std::string &part, const std::string &peg);
}  // namespace ompl_semantic

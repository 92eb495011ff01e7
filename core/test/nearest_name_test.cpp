#include "core/nearest_name.h"

#include <catch2/catch.hpp>

using tailsim::did_you_mean;
using tailsim::edit_distance;
using tailsim::nearest_name;

TEST_CASE("edit distance counts insertions, deletions, substitutions and adjacent swaps") {
  CHECK(edit_distance("", "") == 0);
  CHECK(edit_distance("", "abc") == 3);
  CHECK(edit_distance("pipeline", "pipeline") == 0);
  CHECK(edit_distance("pipline", "pipeline") == 1);    // one deletion
  CHECK(edit_distance("pipeeline", "pipeline") == 1);  // one insertion
  CHECK(edit_distance("pipelene", "pipeline") == 1);   // one substitution
  CHECK(edit_distance("ipeline", "pipeline") == 1);
  CHECK(edit_distance("tnue", "tune") == 1);       // one swap of neighbours
  CHECK(edit_distance("kitten", "sitting") == 3);  // the textbook pair
  CHECK(edit_distance("ca", "abc") == 3);          // OSA, not full Damerau (which gives 2)
}

TEST_CASE("the nearest name is suggested only when it is close for the word's length") {
  const std::vector<std::string> commands{"pipeline", "pushover", "replay", "estimate", "tune"};
  CHECK(nearest_name("pipline", commands) == "pipeline");
  CHECK(nearest_name("estmate", commands) == "estimate");
  CHECK(nearest_name("tnue", commands) == "tune");
  CHECK_FALSE(nearest_name("banana", commands));    // nothing within 2 edits
  CHECK_FALSE(nearest_name("pipeline", commands));  // an exact name is not a misspelling
  CHECK_FALSE(nearest_name("tu", commands));        // 'tune' is 2 away; short words allow 1
  CHECK(did_you_mean("replya", commands) == " (did you mean 'replay'?)");
  CHECK(did_you_mean("zzz", commands).empty());
}

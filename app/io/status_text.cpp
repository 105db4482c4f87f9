#include "app/io/status_text.h"

namespace clm {

const char* status_name(TemporalStatus s) {
  switch (s) {
    case TemporalStatus::complete: return "complete";
    case TemporalStatus::failed: return "failed";
    case TemporalStatus::undecided: return kUndecided;
  }
  return kUndecided;
}

const char* certainty_name(Certainty c) {
  switch (c) {
    case Certainty::yes: return "yes";
    case Certainty::no: return "no";
    case Certainty::undecided: return kUndecided;
  }
  return kUndecided;
}

const char* verdict_name(Certainty c) {
  switch (c) {
    case Certainty::yes: return "holds";
    case Certainty::no: return "fails";
    case Certainty::undecided: return kUndecided;
  }
  return kUndecided;
}

}  // namespace clm

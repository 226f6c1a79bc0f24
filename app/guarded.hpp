#pragma once
// Every error a command can meet, turned into one line on stderr and the exit status that names its kind
// (app/exit_codes.hpp). The one place where exceptions become exit statuses.
#include <cstdio>
#include <exception>
#include <stdexcept>

#include "app/exit_codes.hpp"
#include "config/error.hpp"
#include "replica/replica.hpp"
#include "store/mismatch.hpp"

namespace gd::app {

template <class F>
int guarded(F&& body) {
  try {
    return body();
  } catch (const cfg::Error& e) {
    std::fprintf(stderr, "graindrag: %s\n", e.what());
    return kBadInput;
  } catch (const store::Mismatch& e) {
    std::fprintf(stderr, "graindrag: %s\n", e.what());
    return kBadInput;
  } catch (const BlowUp& e) {
    std::fprintf(stderr, "\ngraindrag: %s\n", e.what());
    return kBlowUp;
  } catch (const replica::SettleTimeout& e) {
    std::fprintf(stderr, "\ngraindrag: %s\n", e.what());
    return kNoRest;
  } catch (const std::logic_error& e) {
    std::fprintf(stderr, "graindrag: internal error (a bug in graindrag, not in its input; please report it): %s\n",
                 e.what());
    return kFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "graindrag: %s\n", e.what());
    return kFailed;
  }
}

}  // namespace gd::app

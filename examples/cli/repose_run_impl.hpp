// SPDX-License-Identifier: MIT
/// \file
/// \brief repose_run for one law type, and the definitions of repose_run_parts.hpp.
///        Included only by repose_run_part<K>.cpp, which instantiate one part each.
#pragma once

#include "repose_card.hpp"
#include "repose_run_parts.hpp"

#include <capillary/laws.hpp>

#include <cstddef>
#include <memory>
#include <string>
#include <utility>

namespace capillary_cli {

namespace detail {

/// repose_run over scenario::hollow_cylinder<L, C>: every call forwards.
template <class L, class C>
class repose_run_of final : public repose_run {
 public:
  repose_run_of() = default;
  repose_run_of(const scenario::cylinder_test& card, const L& law) : h_(card, law, C{}) {}

  const scenario::cylinder_test& card() const override { return h_.card(); }
  const scenario::cylinder_state& state() const override { return h_.state(); }
  scenario::phase current_phase() const override { return h_.current_phase(); }
  bool done() const override { return h_.done(); }
  std::uint64_t steps() const override { return h_.steps(); }
  std::uint64_t list_builds() const override { return h_.engine().rebuilds(); }
  double time() const override { return h_.time(); }
  std::size_t particles() const override { return h_.engine().size(); }
  const char* law_name() const override { return L::name; }
  json law_json() const override { return repose_law_json<L, C>(h_.engine().law()); }
  double wall_seconds() const override { return wall_seconds_; }
  void set_wall_seconds(double s) override { wall_seconds_ = s; }

  void generate() override { h_.generate(); }
  void start_from_packing(std::istream& is, const scenario::cylinder_test& card) override {
    wall_seconds_ = wall_seconds_of(h_.start_from_packing(is, card));
  }
  void set_phase_callback(std::function<void(scenario::phase)> f) override { h_.set_phase_callback(std::move(f)); }
  void set_settled_callback(std::function<void()> f) override { h_.set_settled_callback(std::move(f)); }
  bool run(const std::function<bool()>& stop,
           const std::function<void(const scenario::progress_info&)>& on_check) override {
    return h_.run(stop, on_check);
  }

  capillary::dem::io::particle_frame frame() const override { return h_.frame(); }
  std::vector<capillary::dem::io::bridge_cell> bridges() const override {
    return capillary::dem::io::bridge_cells_of(h_.engine());
  }
  std::vector<capillary::dem::wall<double>> walls() const override { return h_.engine().walls(); }
  capillary::dem::analysis::packing_result measure_packing(
      const capillary::dem::analysis::packing_options& o) const override {
    const auto& e = h_.engine();
    return capillary::dem::analysis::measure_packing(e.position(0), e.position(1), e.position(2), e.radius(), o);
  }
  scenario::cylinder_result result() const override { return h_.result(); }
  void save(std::ostream& os) const override { h_.save(os, wall_seconds_record(wall_seconds_)); }
  void load(std::istream& is) { wall_seconds_ = wall_seconds_of(h_.load(is)); }

 private:
  scenario::hollow_cylinder<L, C> h_;
  double wall_seconds_ = 0;  ///< the front end's, kept in the checkpoint's caller record
};

template <std::size_t Part, std::size_t I, class L, class F>
void visit_if_in_part(F& f) {
  if constexpr (I % repose_run_parts == Part && repose_law_compiled(L::name)) f(L{});
}

template <std::size_t Part, class F, class... Ls, std::size_t... I>
void for_each_law_in_part(capillary::type_list<Ls...>, std::index_sequence<I...>, F&& f) {
  (visit_if_in_part<Part, I, Ls>(f), ...);
}

/// Calls `f(L{})` for every law L of part `Part` of `all_laws`.
template <std::size_t Part, class F>
void for_each_law_in_part(F&& f) {
  for_each_law_in_part<Part>(capillary::all_laws{}, std::make_index_sequence<capillary::all_laws::size>{}, f);
}

}  // namespace detail

template <std::size_t Part>
std::unique_ptr<repose_run> make_repose_run_in_part(const std::string& law, const law_options& options,
                                                    const scenario::cylinder_test& card) {
  std::unique_ptr<repose_run> r;
  detail::for_each_law_in_part<Part>([&](auto tag) {
    using L = decltype(tag);
    if (law == L::name)
      r = std::make_unique<detail::repose_run_of<L, typename L::default_rupture>>(card, detail::make_law<L>(options));
  });
  return r;
}

template <std::size_t Part>
std::unique_ptr<repose_run> load_repose_run_in_part(const std::string& law, std::istream& checkpoint) {
  std::unique_ptr<repose_run> r;
  detail::for_each_law_in_part<Part>([&](auto tag) {
    using L = decltype(tag);
    if (law != L::name) return;
    auto run = std::make_unique<detail::repose_run_of<L, typename L::default_rupture>>();
    run->load(checkpoint);
    r = std::move(run);
  });
  return r;
}

}  // namespace capillary_cli

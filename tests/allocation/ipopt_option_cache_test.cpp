// The option cache in front of Ipopt's options list (vtol/allocation/ipopt_option_cache.hpp):
// every read answers what the plain list answers, defaults included, before and after a
// change.
#include <gtest/gtest.h>

#include <coin/IpIpoptApplication.hpp>

#include "vtol/allocation/ipopt_option_cache.hpp"

namespace vtol::allocation {
namespace {

struct Lists {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> registry = IpoptApplicationFactory();
  Ipopt::SmartPtr<Ipopt::OptionsList> plain = new Ipopt::OptionsList(registry->RegOptions(), registry->Jnlst());
  Ipopt::SmartPtr<IpoptOptionCache> cached = new IpoptOptionCache(registry->RegOptions(), registry->Jnlst());

  void set_number(const std::string& tag, double value) {
    plain->SetNumericValue(tag, value);
    cached->SetNumericValue(tag, value);
  }
  void set_string(const std::string& tag, const std::string& value) {
    plain->SetStringValue(tag, value);
    cached->SetStringValue(tag, value);
  }
  // Reads every kind twice from the cache (the second from its table) and once from the list.
  void expect_same_answers(const std::string& prefix) const {
    for (int read = 0; read < 2; ++read) {
      double n_plain = -1, n_cached = -2;
      EXPECT_EQ(plain->GetNumericValue("mu_init", n_plain, prefix), cached->GetNumericValue("mu_init", n_cached, prefix));
      EXPECT_EQ(n_plain, n_cached);
      EXPECT_EQ(plain->GetNumericValue("tol", n_plain, prefix), cached->GetNumericValue("tol", n_cached, prefix));
      EXPECT_EQ(n_plain, n_cached);
      Ipopt::Index i_plain = -1, i_cached = -2;
      EXPECT_EQ(plain->GetIntegerValue("max_iter", i_plain, prefix), cached->GetIntegerValue("max_iter", i_cached, prefix));
      EXPECT_EQ(i_plain, i_cached);
      EXPECT_EQ(plain->GetEnumValue("mu_strategy", i_plain, prefix), cached->GetEnumValue("mu_strategy", i_cached, prefix));
      EXPECT_EQ(i_plain, i_cached);
      bool b_plain = false, b_cached = true;
      EXPECT_EQ(plain->GetBoolValue("warm_start_init_point", b_plain, prefix),
                cached->GetBoolValue("warm_start_init_point", b_cached, prefix));
      EXPECT_EQ(b_plain, b_cached);
      std::string s_plain = "a", s_cached = "b";
      EXPECT_EQ(plain->GetStringValue("linear_solver", s_plain, prefix),
                cached->GetStringValue("linear_solver", s_cached, prefix));
      EXPECT_EQ(s_plain, s_cached);
    }
  }
};

TEST(IpoptOptionCache, AnswersLikeTheListWithDefaults) {
  const Lists lists;
  lists.expect_same_answers("");
}

TEST(IpoptOptionCache, AnswersTheNewValueAfterEveryChange) {
  Lists lists;
  lists.expect_same_answers("");
  lists.set_number("mu_init", 1e-7);
  lists.set_string("mu_strategy", "monotone");
  lists.set_string("warm_start_init_point", "yes");
  lists.expect_same_answers("");
  double mu = 0;
  ASSERT_TRUE(lists.cached->GetNumericValue("mu_init", mu, ""));
  EXPECT_EQ(mu, 1e-7);
  lists.set_number("mu_init", 1e-9);
  lists.set_string("warm_start_init_point", "no");
  lists.expect_same_answers("");
  ASSERT_TRUE(lists.cached->GetNumericValue("mu_init", mu, ""));
  EXPECT_EQ(mu, 1e-9);
}

TEST(IpoptOptionCache, KeepsPrefixedOptionsApart) {
  Lists lists;
  lists.set_number("resto.mu_init", 1e-3);
  lists.set_number("mu_init", 1e-8);
  lists.expect_same_answers("resto.");
  lists.expect_same_answers("");
  double mu = 0;
  lists.cached->GetNumericValue("mu_init", mu, "resto.");
  EXPECT_EQ(mu, 1e-3);
  lists.cached->GetNumericValue("mu_init", mu, "");
  EXPECT_EQ(mu, 1e-8);
}

TEST(IpoptOptionCache, ASetReachesTheReadsItChanges) {
  Lists lists;
  lists.set_number("mu_init", 1e-8);
  lists.expect_same_answers("resto.");  // found under the name alone
  lists.set_number("resto.mu_init", 1e-3);
  lists.expect_same_answers("resto.");
  lists.expect_same_answers("");
}

TEST(IpoptOptionCache, StillRejectsAnUnknownOption) {
  const Lists lists;
  double value = 0;
  EXPECT_ANY_THROW(lists.cached->GetNumericValue("no_such_option", value, ""));
  EXPECT_ANY_THROW(lists.cached->GetNumericValue("no_such_option", value, ""));
  // Names are case-sensitive: another spelling of a known one is refused as well.
  EXPECT_ANY_THROW(lists.plain->GetNumericValue("Mu_Init", value, ""));
  EXPECT_ANY_THROW(lists.cached->GetNumericValue("Mu_Init", value, ""));
}

}  // namespace
}  // namespace vtol::allocation

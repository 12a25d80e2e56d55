#include "history/kernel_table.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "history/kernel_fit/shipped_kernel_tables.hpp"

namespace riley::history {
namespace {

struct Term {
  double a;
  double t_normalized;
};

// Thesis Appendix F, Table F.1: a_i and t̃_i minimizing the I_1 cost (Eq. 3.41), m = 1 … 10.
// Cross-checked digit by digit against the author's implementation (Kratos SwimmingDEMApplication,
// basset_force_tools.cpp, "AbsValue" set). The m = 9 and m = 10 rows share t̃_1 = 0.1878604572 in
// both sources, i.e. it is not an extraction artefact (see docs/verification/history.md).
constexpr std::array<Term, 1> kI1m1{{{1.046347992, 1.581186674}}};
constexpr std::array<Term, 2> kI1m2{{{0.566192817, 0.717656182}, {0.864298391, 8.925153279}}};
constexpr std::array<Term, 3> kI1m3{
    {{0.440072204, 0.482318894}, {0.538287204, 3.324763126}, {0.807797346, 38.928376132}}};
constexpr std::array<Term, 4> kI1m4{{{0.374397988, 0.365083559},
                                     {0.421322343, 1.820334739},
                                     {0.517872275, 11.809488351},
                                     {0.761539469, 127.109159354}}};
constexpr std::array<Term, 5> kI1m5{{{0.3450551877, 0.3227320427},
                                     {0.3762685526, 1.4017593843},
                                     {0.4383511621, 7.3543952717},
                                     {0.5502868981, 52.9058339347},
                                     {0.7701813938, 699.4337431732}}};
constexpr std::array<Term, 6> kI1m6{{{0.3227460255, 0.2894856389},
                                     {0.3446901326, 1.1312690586},
                                     {0.3924441164, 5.1207861657},
                                     {0.471576099, 29.6345412934},
                                     {0.5990063177, 256.64908268},
                                     {0.7695849793, 4254.1241751139}}};
constexpr std::array<Term, 7> kI1m7{{{0.2931405176, 0.2413624327},
                                     {0.3053190176, 0.8199848671},
                                     {0.3394616674, 3.0838532791},
                                     {0.3924532926, 13.8047974118},
                                     {0.4794140412, 80.9779742728},
                                     {0.5546383969, 696.8320792921},
                                     {0.6207864425, 6133.2449027098}}};
constexpr std::array<Term, 8> kI1m8{{{0.2718360249, 0.2192620346},
                                     {0.2685924185, 0.662026818},
                                     {0.2871214552, 2.0706383247},
                                     {0.3249589764, 7.2825402363},
                                     {0.3805886345, 31.0062809826},
                                     {0.4469592071, 169.6857783353},
                                     {0.5474439544, 1226.001409491},
                                     {0.7637048975, 17271.9375778519}}};
constexpr std::array<Term, 9> kI1m9{{{0.2570818336, 0.1878604572},
                                     {0.2610118588, 0.5420260992},
                                     {0.2799238451, 1.6534881587},
                                     {0.3051985477, 5.5204876302},
                                     {0.3418149337, 20.8847203692},
                                     {0.3892337642, 93.9005719593},
                                     {0.4655655296, 532.1532341216},
                                     {0.6107696402, 4683.3937018005},
                                     {0.784623916, 93277.7129340798}}};
constexpr std::array<Term, 10> kI1m10{{{0.2520642358, 0.1878604572},
                                       {0.254913066, 0.5306382498},
                                       {0.2638832071, 1.5524873935},
                                       {0.2666445191, 4.6517443725},
                                       {0.2806268115, 14.2413555446},
                                       {0.344914608, 50.7413819742},
                                       {0.4566204962, 263.7561507819},
                                       {0.5663046247, 2146.211201895},
                                       {0.6253574036, 26744.590748687},
                                       {0.6932526975, 348322.670028861}}};

// Thesis Appendix F, Table F.2: a_i and t̃_i minimizing the I_2t cost (Eq. 3.45), m = 1 … 10.
// (The author's implementation, "TNorm" set, agrees to the 10 printed digits for m = 2 … 10.)
constexpr std::array<Term, 1> kI2tm1{{{0.9384724434, 1.4300340551}}};
constexpr std::array<Term, 2> kI2tm2{{{0.5470597552, 0.6666835275}, {0.8449767491, 8.3424872407}}};
constexpr std::array<Term, 3> kI2tm3{
    {{0.430797005, 0.4521461414}, {0.5319402016, 3.0597097311}, {0.8046471493, 36.769402335}}};
constexpr std::array<Term, 4> kI2tm4{{{0.3714051613, 0.3505056162},
                                      {0.4221306386, 1.7525741335},
                                      {0.5248827638, 11.6528756138},
                                      {0.7814317902, 136.8864124598}}};
constexpr std::array<Term, 5> kI2tm5{{{0.3335736291, 0.2904610289},
                                      {0.3629331173, 1.203691574},
                                      {0.4197252519, 5.9370324806},
                                      {0.520201698, 39.1450598115},
                                      {0.7661038702, 452.8226228869}}};
constexpr std::array<Term, 6> kI2tm6{{{0.3065928563, 0.2504309713},
                                      {0.3243480187, 0.9103056758},
                                      {0.3615932545, 3.7204976994},
                                      {0.418122689, 18.2727422761},
                                      {0.5168085735, 119.760302387},
                                      {0.7551149413, 1369.9016377844}}};
constexpr std::array<Term, 7> kI2tm7{{{0.2869667584, 0.2229567355},
                                      {0.297777436, 0.7379950193},
                                      {0.3249218804, 2.6583099103},
                                      {0.3631687423, 10.9237321521},
                                      {0.420482447, 54.149026921},
                                      {0.5207711634, 360.6375769122},
                                      {0.7554318595, 4254.1243411105}}};
constexpr std::array<Term, 8> kI2tm8{{{0.2695926115, 0.1998084724},
                                      {0.2751628513, 0.6094217589},
                                      {0.2954155007, 1.9746292865},
                                      {0.3228159111, 7.0527307887},
                                      {0.3602702642, 28.6942745173},
                                      {0.4159293673, 140.1890961279},
                                      {0.5121568839, 911.2555045811},
                                      {0.7402280446, 10263.3419763251}}};
constexpr std::array<Term, 9> kI2tm9{{{0.2560766303, 0.1826244466},
                                      {0.2580812359, 0.5231166336},
                                      {0.2739535236, 1.5665809982},
                                      {0.2950977014, 5.0639463936},
                                      {0.3224941082, 18.0664363914},
                                      {0.3598005017, 73.4054449448},
                                      {0.4151331109, 357.9494752882},
                                      {0.5104760265, 2319.7684648904},
                                      {0.7348997012, 25980.6116922192}}};
constexpr std::array<Term, 10> kI2tm10{{{0.2467020831, 0.1711374102},
                                        {0.2464749444, 0.4695384557},
                                        {0.2597178682, 1.3336047234},
                                        {0.2773405882, 4.038729849},
                                        {0.2995010019, 13.2686834339},
                                        {0.3282822047, 48.3505553197},
                                        {0.3678821811, 202.2013044128},
                                        {0.4276240337, 1029.0899279619},
                                        {0.5335800139, 7177.8752909387},
                                        {0.7652665389, 93277.7373733731}}};

// van Hinsberg, ten Thije Boonkkamp & Clercx (2011), J. Comput. Phys. 230, 1465–1478: the single
// m = 10 set (t̃_i chosen by hand, a_i from minimizing I_2tH, thesis Eq. 3.46). The thesis text
// lists only nine t̃ values; the missing one is t̃_5 = 10, as in every public implementation of the
// paper that we checked (Kratos SwimmingDEM, phasicFlow, and two others agree on all 20 numbers).
constexpr std::array<Term, 10> kVanHinsberg2011{{{0.23477481312586, 0.1},
                                                 {0.28549576238194, 0.3},
                                                 {0.28479416718255, 1.0},
                                                 {0.26149775537574, 3.0},
                                                 {0.32056200511938, 10.0},
                                                 {0.35354490689146, 40.0},
                                                 {0.39635904496921, 190.0},
                                                 {0.42253908596514, 1000.0},
                                                 {0.48317384225265, 6500.0},
                                                 {0.63661146557001, 50000.0}}};

template <std::size_t N>
KernelTable make_table(std::string_view name, const std::array<Term, N>& terms) {
  KernelTable table;
  table.name = std::string(name);
  for (const Term& term : terms) {
    table.a.push_back(term.a);
    table.t_normalized.push_back(term.t_normalized);
  }
  return table;
}

KernelTable i1_table(int m) {
  switch (m) {
    case 1:
      return make_table("I1", kI1m1);
    case 2:
      return make_table("I1", kI1m2);
    case 3:
      return make_table("I1", kI1m3);
    case 4:
      return make_table("I1", kI1m4);
    case 5:
      return make_table("I1", kI1m5);
    case 6:
      return make_table("I1", kI1m6);
    case 7:
      return make_table("I1", kI1m7);
    case 8:
      return make_table("I1", kI1m8);
    case 9:
      return make_table("I1", kI1m9);
    case 10:
      return make_table("I1", kI1m10);
    default:
      throw std::invalid_argument("kernel table \"I1\" has m = 1 … 10 exponentials");
  }
}

KernelTable i2t_table(int m) {
  switch (m) {
    case 1:
      return make_table("I2t", kI2tm1);
    case 2:
      return make_table("I2t", kI2tm2);
    case 3:
      return make_table("I2t", kI2tm3);
    case 4:
      return make_table("I2t", kI2tm4);
    case 5:
      return make_table("I2t", kI2tm5);
    case 6:
      return make_table("I2t", kI2tm6);
    case 7:
      return make_table("I2t", kI2tm7);
    case 8:
      return make_table("I2t", kI2tm8);
    case 9:
      return make_table("I2t", kI2tm9);
    case 10:
      return make_table("I2t", kI2tm10);
    default:
      throw std::invalid_argument("kernel table \"I2t\" has m = 1 … 10 exponentials");
  }
}

}  // namespace

std::vector<std::string> kernel_table_names() {
  std::vector<std::string> names{"I1", "I2t", "van_hinsberg_2011"};
  for (std::string& name : shipped_kernel_table_names())
    names.push_back(std::move(name));  // kernel_fit/
  return names;
}

KernelTable kernel_table(std::string_view name, int exponentials) {
  if (name == "I1") {
    return i1_table(exponentials);
  }
  if (name == "I2t") {
    return i2t_table(exponentials);
  }
  if (name == "van_hinsberg_2011") {
    if (exponentials != 10) {
      throw std::invalid_argument("kernel table \"van_hinsberg_2011\" exists only for m = 10");
    }
    return make_table(name, kVanHinsberg2011);
  }
  if (is_shipped_kernel_table(name))
    return shipped_kernel_table(name, exponentials);  // kernel_fit/
  throw std::invalid_argument("unknown kernel table \"" + std::string(name) +
                              "\" (known: I1, I2t, van_hinsberg_2011, riley_I1, riley_I2t)");
}

}  // namespace riley::history

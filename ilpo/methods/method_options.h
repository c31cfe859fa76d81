#pragma once
/// A method's config section, declared once and bound to the fields of its option struct.
///
/// Each key names a field (or a nested field, through a lambda returning a reference) of the
/// method's options; its default is that field's value in a default-constructed struct, so the
/// struct is the only place a default is written. The config schema (the validator,
/// `ilpo config describe`, docs/config.md) lists the declarations; reading a config fills a
/// default-constructed struct key by key. No LibTorch here: the config layer includes it.
///
///   OptionBinder<BcOptions> keys;
///   keys.add("epochs", &BcOptions::epochs, "passes over the demonstrations", 0, 100000)
///       .add("lr", [](BcOptions& o) -> double& { return o.adam.lr; }, "Adam learning rate", 0, 1)
///       .choice("net", &BcOptions::net_kind, {{"mlp", NetKind::Mlp}, {"conv", NetKind::Conv}},
///               "network family");

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace ilpo::methods {

enum class OptionType { Int, Double, Bool, String, Choice };

/// One key of a method's section, as the config schema shows it.
struct OptionDecl {
  std::string key;  ///< within the section: "epochs" for `ilpo.epochs`
  OptionType type = OptionType::Int;
  std::string default_yaml;  ///< the struct's default, as YAML text
  std::string doc;           ///< one line
  std::optional<double> min = std::nullopt;
  std::optional<double> max = std::nullopt;
  std::vector<std::string> choices = {};
};

/// The values of one method's section of a validated config, by key within the section. The
/// config layer implements it over its tree; every key asked for is one the binder declared, so
/// its value has been checked against the declaration already.
class OptionSource {
 public:
  virtual ~OptionSource() = default;
  virtual int64_t get_int(const std::string& key) const = 0;
  virtual double get_double(const std::string& key) const = 0;
  virtual bool get_bool(const std::string& key) const = 0;
  virtual std::string get_string(const std::string& key) const = 0;
};

/// The shortest decimal text that reads back as `value` ("0.0002", not "0.00020000000000000001").
inline std::string shortest_decimal(double value) {
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  return text;
}

template <class Options>
class OptionBinder {
 public:
  /// A number, flag or string key bound to `field`: a member pointer (`&Options::epochs`) or a
  /// callable returning a reference into the struct (for nested fields). `min`/`max` bound
  /// numbers only.
  template <class Field>
  OptionBinder& add(std::string key, Field field, std::string doc,
                    std::optional<double> min = std::nullopt,
                    std::optional<double> max = std::nullopt) {
    using T = std::remove_reference_t<std::invoke_result_t<Field, Options&>>;
    OptionDecl decl{std::move(key), type_of<T>(), "", std::move(doc), min, max};
    Options defaults;
    decl.default_yaml = to_yaml(std::invoke(field, defaults));
    const std::string k = decl.key;
    readers_.push_back([k, field](Options& options, const OptionSource& source) {
      T& target = std::invoke(field, options);
      if constexpr (std::is_same_v<T, bool>)
        target = source.get_bool(k);
      else if constexpr (std::is_integral_v<T>)
        target = static_cast<T>(source.get_int(k));
      else if constexpr (std::is_floating_point_v<T>)
        target = static_cast<T>(source.get_double(k));
      else
        target = source.get_string(k);
    });
    decls_.push_back(std::move(decl));
    return *this;
  }

  /// A key whose value is one of `names`, stored as the paired value (an enum).
  template <class Field,
            class Value = std::remove_reference_t<std::invoke_result_t<Field, Options&>>>
  OptionBinder& choice(std::string key, Field field,
                       std::vector<std::pair<std::string, Value>> names, std::string doc) {
    OptionDecl decl{std::move(key), OptionType::Choice, "", std::move(doc)};
    Options defaults;
    for (const auto& [name, value] : names) {
      decl.choices.push_back(name);
      if (value == std::invoke(field, defaults)) decl.default_yaml = name;
    }
    if (decl.default_yaml.empty())
      throw std::logic_error("option '" + decl.key + "': the default is none of its choices");
    const std::string k = decl.key;
    readers_.push_back([k, field, names](Options& options, const OptionSource& source) {
      const std::string chosen = source.get_string(k);
      for (const auto& [name, value] : names)
        if (name == chosen) std::invoke(field, options) = value;
    });
    decls_.push_back(std::move(decl));
    return *this;
  }

  const std::vector<OptionDecl>& decls() const { return decls_; }

  /// A default-constructed struct with every declared key read from `source`.
  Options read(const OptionSource& source) const {
    Options options;
    for (const auto& reader : readers_) reader(options, source);
    return options;
  }

 private:
  template <class T>
  static constexpr OptionType type_of() {
    if constexpr (std::is_same_v<T, bool>)
      return OptionType::Bool;
    else if constexpr (std::is_integral_v<T>)
      return OptionType::Int;
    else if constexpr (std::is_floating_point_v<T>)
      return OptionType::Double;
    else {
      static_assert(std::is_same_v<T, std::string>, "options are numbers, flags or strings");
      return OptionType::String;
    }
  }
  template <class T>
  static std::string to_yaml(const T& value) {
    if constexpr (std::is_same_v<T, bool>)
      return value ? "true" : "false";
    else if constexpr (std::is_integral_v<T>)
      return std::to_string(value);
    else if constexpr (std::is_floating_point_v<T>)
      return shortest_decimal(static_cast<double>(value));
    else
      return value.empty() ? "\"\"" : value;
  }

  std::vector<OptionDecl> decls_;
  std::vector<std::function<void(Options&, const OptionSource&)>> readers_;
};

}  // namespace ilpo::methods

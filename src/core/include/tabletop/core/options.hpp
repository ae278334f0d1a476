#pragma once
// Typed options: a parameter struct bound to its configuration keys. Each key is declared once,
// with its one-line doc, its range or choices and the struct field it fills (a path of member
// pointers); its default is that field's in-class initial value. The declarations give the
// ParamSchema (strict YAML parsing, validation, `tabletop describe`, the docs), and `parse` fills
// the struct from resolved Params once, so the code that runs reads typed fields, never strings.
//
//   struct SceneOptions { int cols = 70; double max_aspect = 3.0; };
//   struct MyOptions { int scenes = 100; SceneOptions scene; };
//   OptionSchema<MyOptions> s;
//   s.add("scenes", {1, 100000}, "Number of scenes.", &MyOptions::scenes);
//   s.when("source", "synthetic", [&] {
//     s.add("scene.cols", {8, 1000}, "Grid width [cells].", &MyOptions::scene,
//     &SceneOptions::cols);
//   });
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "tabletop/core/params.hpp"

namespace tabletop {

/// Inclusive bounds of a number, or of each element of a numeric list.
struct Bounds {
  std::optional<double> min, max;
};

namespace options_detail {

template <class T, class M>
constexpr auto& follow(T& obj, M m) {
  return obj.*m;
}
template <class T, class M, class... Ms>
constexpr auto& follow(T& obj, M m, Ms... ms) {
  return follow(obj.*m, ms...);
}

template <class T>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {};

template <class T>
constexpr bool is_integer = std::is_integral_v<T> && !std::is_same_v<T, bool>;

/// The type of the field a path of member pointers leads to from an O.
template <class O, class... Path>
using field_t = std::remove_cvref_t<decltype(follow(std::declval<O&>(), std::declval<Path>()...))>;

template <class... Path>
constexpr bool is_path = (std::is_member_object_pointer_v<Path> && ...) && sizeof...(Path) > 0;

}  // namespace options_detail

template <class O>
class OptionSchema {
 public:
  /// A field of type bool, an integer, float/double, std::string, or a std::vector of
  /// std::string, std::int64_t/int or double; `bounds` apply to numbers and numeric lists.
  template <class... Path>
  requires options_detail::is_path<Path...> OptionSchema& add(const std::string& key, Bounds bounds,
                                                              const std::string& doc,
                                                              Path... path) {
    using T = options_detail::field_t<O, Path...>;
    const T& def = options_detail::follow(defaults_, path...);
    if constexpr (std::is_same_v<T, bool>) {
      schema_.add_bool(key, def, doc);
      read(
          key, [key](const Params& p, T& f) { f = p.get_bool(key); }, path...);
    } else if constexpr (options_detail::is_integer<T>) {
      schema_.add_int(key, static_cast<std::int64_t>(def), bounds.min, bounds.max, doc);
      read(
          key, [key](const Params& p, T& f) { f = static_cast<T>(p.get_int(key)); }, path...);
    } else if constexpr (std::is_floating_point_v<T>) {
      schema_.add_double(key, static_cast<double>(def), bounds.min, bounds.max, doc);
      read(
          key, [key](const Params& p, T& f) { f = static_cast<T>(p.get_double(key)); }, path...);
    } else if constexpr (std::is_same_v<T, std::string>) {
      schema_.add_string(key, def, doc);
      read(
          key, [key](const Params& p, T& f) { f = p.get_string(key); }, path...);
    } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {  // any texts
      schema_.add_choice_list(key, def, {}, doc);
      read(
          key, [key](const Params& p, T& f) { f = p.get_string_list(key); }, path...);
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      schema_.add_double_list(key, def, bounds.min, bounds.max, doc);
      read(
          key, [key](const Params& p, T& f) { f = p.get_double_list(key); }, path...);
    } else if constexpr (options_detail::is_vector<T>::value &&
                         options_detail::is_integer<typename T::value_type>) {
      schema_.add_int_list(key, std::vector<std::int64_t>(def.begin(), def.end()), bounds.min,
                           bounds.max, doc);
      read(
          key,
          [key](const Params& p, T& f) {
            const auto& v = p.get_int_list(key);
            f.assign(v.begin(), v.end());
          },
          path...);
    } else {
      static_assert(sizeof(T) == 0, "OptionSchema::add: unsupported field type");
    }
    return *this;
  }
  /// The same without bounds (flags, texts, unconstrained numbers).
  template <class... Path>
  requires options_detail::is_path<Path...> OptionSchema& add(const std::string& key,
                                                              const std::string& doc,
                                                              Path... path) {
    return add(key, Bounds{}, doc, path...);
  }

  /// A std::string that is one of `allowed`, or a std::vector<std::string> of them (no repeats).
  template <class... Path>
  requires options_detail::is_path<Path...> OptionSchema& add_choice(
      const std::string& key, std::vector<std::string> allowed, const std::string& doc,
      Path... path) {
    using T = options_detail::field_t<O, Path...>;
    const T& def = options_detail::follow(defaults_, path...);
    if constexpr (std::is_same_v<T, std::string>) {
      schema_.add_choice(key, def, std::move(allowed), doc);
      read(
          key, [key](const Params& p, T& f) { f = p.get_string(key); }, path...);
    } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
      schema_.add_choice_list(key, def, std::move(allowed), doc);
      read(
          key, [key](const Params& p, T& f) { f = p.get_string_list(key); }, path...);
    } else {
      static_assert(sizeof(T) == 0, "OptionSchema::add_choice: a std::string or a list of them");
    }
    return *this;
  }

  /// An enum field, written in configs by the names of `names` (in that order in the docs).
  template <class... Path>
  requires options_detail::is_path<Path...> OptionSchema& add_enum(
      const std::string& key,
      std::vector<std::pair<std::string, options_detail::field_t<O, Path...>>> names,
      const std::string& doc, Path... path) {
    using T = options_detail::field_t<O, Path...>;
    static_assert(std::is_enum_v<T>, "OptionSchema::add_enum: the field is not an enum");
    std::vector<std::string> allowed;
    std::string def;
    for (const auto& [name, value] : names) {
      allowed.push_back(name);
      if (value == options_detail::follow(defaults_, path...)) def = name;
    }
    if (def.empty()) throw std::logic_error(key + ": the field's default has no name");
    schema_.add_choice(key, def, allowed, doc);
    read(
        key,
        [key, names](const Params& p, T& f) {
          for (const auto& [name, value] : names)
            if (name == p.get_string(key)) f = value;
        },
        path...);
    return *this;
  }

  /// The keys declared by `declare` apply only when `key` has the value `value` (setting one
  /// otherwise is the "set but unused" error).
  OptionSchema& when(const std::string& key, const std::string& value,
                     const std::function<void()>& declare) {
    if (!when_key_.empty()) throw std::logic_error("OptionSchema::when: nested conditions");
    when_key_ = key;
    when_value_ = value;
    declare();
    when_key_.clear();
    when_value_.clear();
    return *this;
  }

  const ParamSchema& params() const { return schema_; }
  /// The struct filled from resolved Params (every declared key; those that do not apply keep
  /// their defaults).
  O parse(const Params& p) const {
    O o{};
    for (const auto& r : readers_) r(p, o);
    return o;
  }

 private:
  template <class Fill, class... Path>
  void read(const std::string& key, Fill fill, Path... path) {
    if (!when_key_.empty()) schema_.only_if(when_key_, when_value_);
    readers_.push_back(
        [fill, path...](const Params& p, O& o) { fill(p, options_detail::follow(o, path...)); });
    (void)key;
  }

  O defaults_{};
  ParamSchema schema_;
  std::vector<std::function<void(const Params&, O&)>> readers_;
  std::string when_key_, when_value_;
};

/// The schema `declare` builds, built once per options struct (each study's `options()`).
template <class O>
const OptionSchema<O>& declared_once(void (*declare)(OptionSchema<O>&)) {
  static const OptionSchema<O> kSchema = [declare] {
    OptionSchema<O> s;
    declare(s);
    return s;
  }();
  return kSchema;
}

/// An index into a list of `count` things (an example scene, an example object): Params::fail
/// naming `key` with "<index> is not <what> (<count_text>)" when it is out of range.
inline void check_index(const Params& p, const std::string& key, std::int64_t index,
                        std::int64_t count, const std::string& what,
                        const std::string& count_text) {
  if (index >= count)
    p.fail(key, std::to_string(index) + " is not " + what + " (" + count_text + ")");
}

}  // namespace tabletop

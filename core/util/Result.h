#pragma once

#include <QString>

#include <cassert>
#include <utility>
#include <variant>

namespace swarm {

/// The reason an operation at a boundary failed: where (file, field, packet offset) and what was
/// expected. Errors are values, never bools, so the reason reaches the operator.
struct Error
{
    QString where;
    QString what;

    QString toString() const { return where.isEmpty() ? what : where + QStringLiteral(": ") + what; }
};

/// A value or the Error explaining why there is none (std::expected arrives only with C++23).
template <typename T>
class [[nodiscard]] Result
{
public:
    Result(T value) : m_state(std::move(value)) {}
    Result(Error error) : m_state(std::move(error)) {}

    bool ok() const { return std::holds_alternative<T>(m_state); }
    explicit operator bool() const { return ok(); }

    const T &value() const &
    {
        assert(ok());
        return std::get<T>(m_state);
    }
    T &value() &
    {
        assert(ok());
        return std::get<T>(m_state);
    }
    T &&value() &&
    {
        assert(ok());
        return std::get<T>(std::move(m_state));
    }
    const T &operator*() const & { return value(); }
    const T *operator->() const { return &value(); }

    const Error &error() const
    {
        assert(!ok());
        return std::get<Error>(m_state);
    }

private:
    std::variant<T, Error> m_state;
};

/// Result of an operation that yields nothing but can fail.
struct Done
{
};
using Status = Result<Done>;

inline Error makeError(QString where, QString what)
{
    return Error{std::move(where), std::move(what)};
}

} // namespace swarm

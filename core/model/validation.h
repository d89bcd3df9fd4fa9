#pragma once

#include "model/model.h"

#include <optional>

namespace sema::validation {

constexpr int MaxDescLength = 255; // the paper: Desc, up to 255 characters

inline Status checkDesc(const QString &what, const QString &name, const QString &desc)
{
    if (desc.size() > MaxDescLength)
        return Error{Model::tr("the description of %1 '%2' has %3 characters (at most %4)")
                         .arg(what, name)
                         .arg(desc.size())
                         .arg(MaxDescLength)};
    return {};
}

inline Status checkPercent(const QString &what, const QString &name, std::optional<int> v)
{
    if (v && (*v < 0 || *v > 100))
        return Error{Model::tr("%1 of '%2' is %3 (expected 0..100)").arg(what, name).arg(*v)};
    return {};
}

} // namespace sema::validation

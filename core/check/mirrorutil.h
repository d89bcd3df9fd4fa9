#pragma once

// Small list helpers of the mirror's two source files.
#include "model/types.h"

#include <QHash>

namespace sema::check::detail {

template<class List> void removeOne(List &list, Id id)
{
    if (qsizetype i = list.indexOf(id); i >= 0)
        list.erase(list.begin() + i);
}

} // namespace sema::check::detail

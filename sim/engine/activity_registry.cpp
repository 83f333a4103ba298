#include "sim/engine/activity_registry.h"

#include <algorithm>

namespace gap8 {

const char* activity_unit_name(ActivityUnit unit) {
    switch (unit) {
    case ActivityUnit::Count: return "count";
    case ActivityUnit::Cycles: return "cycles";
    case ActivityUnit::Bytes: return "bytes";
    case ActivityUnit::Flag: return "flag";
    }
    return "?";
}

void ActivityRegistry::insert(ActivityCounter counter) {
    if (counter.path.empty() || counter.path.front() == '/' || counter.path.back() == '/')
        throw std::logic_error("activity counter path '" + counter.path + "' is malformed");
    if (!index_.emplace(counter.path, counters_.size()).second)
        throw std::logic_error("activity counter " + counter.path + " registered twice");
    counters_.push_back(std::move(counter));
}

void ActivityRegistry::add(std::string path, ActivityUnit unit, const uint64_t* counter) {
    insert({.path = std::move(path), .unit = unit, .value = counter});
}

void ActivityRegistry::add_computed(std::string path, ActivityUnit unit, ActivityCounter::Compute compute,
                                    const void* context) {
    insert({.path = std::move(path), .unit = unit, .compute = compute, .context = context});
}

const ActivityCounter* ActivityRegistry::find(std::string_view path) const {
    const auto it = index_.find(std::string(path));
    return it == index_.end() ? nullptr : &counters_[it->second];
}

uint64_t ActivityRegistry::value(std::string_view path, TimePs at) const {
    const ActivityCounter* c = find(path);
    if (!c) throw std::out_of_range("no activity counter " + std::string(path));
    return c->read(at);
}

std::vector<std::string> ActivityRegistry::children(std::string_view prefix) const {
    std::vector<std::string> names;
    const std::string head = prefix.empty() ? std::string() : std::string(prefix) + "/";
    for (const ActivityCounter& c : counters_) {
        if (c.path.compare(0, head.size(), head) != 0) continue;
        const std::size_t end = c.path.find('/', head.size());
        std::string name = c.path.substr(head.size(), end == std::string::npos ? end : end - head.size());
        if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(std::move(name));
    }
    return names;
}

} // namespace gap8

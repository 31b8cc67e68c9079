// a profile format owner with two quantities (the check reads the names from this table)
const std::array<QuantityInfo, quantity_count> quantity_info = {{
    {"packing_fraction", "1"},
    {"normalized_fluidity", "1"},
}};

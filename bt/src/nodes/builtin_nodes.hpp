#pragma once
// Registers BT.CPP 4.10's built-in nodes under their XML names.

namespace dmsnav::bt {

class BtFactory;

void registerBuiltinNodes(BtFactory& factory);

}  // namespace dmsnav::bt

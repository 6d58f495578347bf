// SIGINT and SIGTERM end a render cleanly: the handler only raises a flag; long loops check it
// and throw `interrupted`, so every temporary file is removed by its owner on the way out and
// an earlier output stays intact. A second signal, half a second or more after the first, ends
// the process at once.
#pragma once

#include "core/error.hpp"

namespace kyvadlo {

class interrupted : public error {
public:
    interrupted() : error("interrupted by a signal; the output being written was discarded") {}
};

void install_interrupt_handlers();
// Blocks SIGINT and SIGTERM, a mask that exec keeps: the executable exec'd then receives a
// signal sent during its start-up once its handlers are in place, instead of dying of it.
void block_interrupts_for_exec();
// Undoes block_interrupts_for_exec where no exec follows and nothing needs cleaning up (the
// front printing a help text): a signal then ends the process as it would any program.
void unblock_interrupts();
bool interrupt_requested();
inline void throw_if_interrupted() {
    if (interrupt_requested()) throw interrupted();
}

}  // namespace kyvadlo

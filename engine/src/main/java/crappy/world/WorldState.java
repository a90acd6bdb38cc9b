package crappy.world;

import crappy.dynamics.DynamicsState;
import crappy.dynamics.WarmStartState;

/**
 * A full, restorable state of a world between updates: every body and connector with all their
 * changeable values, the id allocators, the update count and clock, and the configuration.
 * Restoring it and updating with the same inputs continues bit for bit as the original did.
 *
 * @param contacts the contact solver's warm-start cache (impulses and friction anchors)
 * @param timeBase simulated time at update {@code timeBaseCount}, after which every update has
 *     lasted {@code timeDeltaT}; time = timeBase + (updateCount - timeBaseCount) · timeDeltaT
 */
public record WorldState(DynamicsState dynamics, WarmStartState contacts, long updateCount, double timeBase, long timeBaseCount,
        double timeDeltaT, long stateHash, WorldConfig config) {
}

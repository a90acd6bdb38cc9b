package crappy.dynamics;

import java.util.List;

/** A captured {@link Dynamics}: bodies, connectors and joints in id order plus the id allocators. Immutable. */
public record DynamicsState(List<BodyState> bodies, List<ConnectorState> connectors, int nextBodyId,
        int nextConnectorId, JointsState joints) {
    public DynamicsState {
        bodies = List.copyOf(bodies);
        connectors = List.copyOf(connectors);
    }
}

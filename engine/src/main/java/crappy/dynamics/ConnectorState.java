package crappy.dynamics;

/** A connector's captured values: its definition lives in the connector itself, which never changes. */
public record ConnectorState(Connector connector, double length, double tension) {
}

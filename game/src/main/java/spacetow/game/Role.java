package spacetow.game;

/** The two bodies the player cares about; events say which one they concern. */
public enum Role {
    SHIP, PAYLOAD
}

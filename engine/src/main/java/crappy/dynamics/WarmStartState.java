package crappy.dynamics;

/**
 * A captured contact warm-start cache (impulses and friction anchors per contact point), part of a
 * world's full state. Immutable: restoring copies it again.
 */
public final class WarmStartState {
    public static final WarmStartState EMPTY = new WarmStartState(new WarmStartCache.Entries());

    private final WarmStartCache.Entries entries;

    WarmStartState(WarmStartCache.Entries entries) {
        this.entries = entries;
    }

    WarmStartCache.Entries entries() {
        return entries;
    }

    /** Number of cached contact points. */
    public int size() {
        return entries.size;
    }
}

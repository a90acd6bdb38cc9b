package crappy.dynamics;

/**
 * What the engine tells a body's owner. Every method defaults to doing nothing, so an owner
 * implements only what it needs. Callbacks run on the thread that runs the update, inside it, in a
 * deterministic order (body id order for collisions, request order for removals); changes they
 * request are queued and applied after the current iteration.
 */
public interface BodyCallbacks {
    /** No callbacks. */
    BodyCallbacks NONE = new BodyCallbacks() {
    };

    /** This body touched {@code other} during this iteration (after any impulses were applied). */
    default void collidedWith(BodyView other) {
    }

    /** Once per iteration in which this body touched anything: the OR of the tags of everything it touched. */
    default void collidedWithTags(int tagBitsOr) {
    }

    /** This body has just been taken out of the world. */
    default void removedFromWorld() {
    }
}

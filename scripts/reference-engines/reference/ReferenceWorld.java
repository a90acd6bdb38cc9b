package reference;

/**
 * A reference engine's world converted from a {@link SceneWorld}: body i is the scene's body i
 * (creation order), so poses can be mirrored back and masses compared body by body.
 */
interface ReferenceWorld {
    /** Simulates one fixed step of 1/60 s at the engine's default iteration counts. */
    void step();

    int bodyCount();

    /** Mass of body i as the engine computed it (0 for static bodies). */
    double mass(int i);

    /** World x of body i's origin, the point its shape is defined relative to. */
    double originX(int i);

    /** World y of body i's origin. */
    double originY(int i);

    /** Body i's angle in radians. */
    double angle(int i);
}

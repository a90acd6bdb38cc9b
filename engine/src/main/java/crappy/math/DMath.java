package crappy.math;

/**
 * The deterministic math facade: every transcendental function the engine and the game use goes
 * through here, backed by {@link StrictMath}. {@code Math.sin} and friends may be intrinsified
 * differently by the interpreter, C1 and C2 (and differ between JDKs); {@code StrictMath} is
 * specified bit for bit (fdlibm), so traces replay identically everywhere. {@code sqrt}, {@code
 * abs}, {@code min}, {@code max} and {@code fma} are exactly rounded by IEEE 754 and are safe in
 * {@link Math}; they are mirrored here only for convenience.
 */
public final class DMath {
    public static final double PI = StrictMath.PI;
    public static final double TWO_PI = 2.0 * StrictMath.PI;

    private DMath() {
    }

    public static double sin(double a) {
        return StrictMath.sin(a);
    }

    public static double cos(double a) {
        return StrictMath.cos(a);
    }

    public static double tan(double a) {
        return StrictMath.tan(a);
    }

    public static double asin(double a) {
        return StrictMath.asin(a);
    }

    public static double acos(double a) {
        return StrictMath.acos(a);
    }

    public static double atan(double a) {
        return StrictMath.atan(a);
    }

    public static double atan2(double y, double x) {
        return StrictMath.atan2(y, x);
    }

    public static double exp(double a) {
        return StrictMath.exp(a);
    }

    public static double log(double a) {
        return StrictMath.log(a);
    }

    public static double pow(double a, double b) {
        return StrictMath.pow(a, b);
    }

    public static double tanh(double a) {
        return StrictMath.tanh(a);
    }

    public static double hypot(double x, double y) {
        return StrictMath.hypot(x, y);
    }

    /** Exactly rounded square root (IEEE 754); identical everywhere. */
    public static double sqrt(double a) {
        return StrictMath.sqrt(a);
    }

    /** {@code a} wrapped into [-π, π). */
    public static double wrapAngle(double a) {
        double wrapped = a - TWO_PI * StrictMath.floor((a + PI) / TWO_PI);
        return wrapped >= PI ? wrapped - TWO_PI : wrapped;
    }
}

package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;

import com.fasterxml.jackson.core.io.NumberOutput;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

/**
 * {@link ShortestDecimal} writes exactly what Jackson's fast writer writes, which the event
 * descriptions of {@code /foxglove/log} were made with: for doubles of every bit pattern (so
 * every decimal exponent and the subnormals), for the values a game writes (fuel, positions,
 * small integers, their neighbours one ulp away), and for the edges of the formats.
 */
class ShortestDecimalTest {
    private static final int RANDOM = 250_000;

    @Test
    void everyKindOfDoubleIsWrittenAsJacksonWritesIt() {
        SplittableRandom random = new SplittableRandom(17);
        StringBuilder text = new StringBuilder();
        for (int i = 0; i < RANDOM; i++) {
            check(Double.longBitsToDouble(random.nextLong()), text);
            double game = (random.nextDouble() - 0.5) * Math.pow(10, random.nextInt(-6, 9));
            check(game, text);
            check(Math.nextUp(game), text);
            check(Math.rint(game), text);
        }
    }

    @Test
    void theEdgesOfTheFormatsAreWrittenAsJacksonWritesThem() {
        double[] edges = {0.0, -0.0, Double.NaN, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.MIN_VALUE,
            -Double.MIN_VALUE, 2 * Double.MIN_VALUE, 3 * Double.MIN_VALUE, Double.MIN_NORMAL, Double.MAX_VALUE, 1e-3,
            9.999999999999998e-4, 1e7, 9999999.999999998, 1.0, 0.1, 0.2, 0.3, 1e23, 2e23, 8.41e21, 5e-324, 1.0E-322,
            4.9e-324, 2.0E-3, 123456789012345680.0, 9007199254740992.0, 9007199254740993.0, 1.7976931348623157e308,
            100, 1000, 12345, 0.5, 0.25, 0.125, 3.0e-5};
        StringBuilder text = new StringBuilder();
        for (double e : edges) {
            check(e, text);
            check(Math.nextUp(e), text);
            check(Math.nextDown(e), text);
        }
        for (int p = -325; p <= 309; p++) {
            double power = Double.parseDouble("1e" + p);
            check(power, text);
            check(Math.nextUp(power), text);
            check(Math.nextDown(power), text);
        }
        for (int p = -1074; p <= 1023; p++) {
            check(Math.scalb(1.0, p), text);
        }
    }

    /** Appended after other text, as a description does. */
    private static void check(double v, StringBuilder text) {
        text.setLength(0);
        text.append("x=");
        ShortestDecimal.append(text, v);
        assertEquals("x=" + NumberOutput.toString(v, true), text.toString(), "bits " + Long.toHexString(
                Double.doubleToRawLongBits(v)));
    }
}

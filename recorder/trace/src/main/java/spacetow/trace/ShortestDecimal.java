package spacetow.trace;

import java.math.BigInteger;
import java.util.concurrent.atomic.AtomicReferenceArray;

/**
 * A double as the shortest decimal that reads back as it, appended to a {@link StringBuilder}
 * without allocating: the text Jackson's fast writer ({@code NumberOutput.toString(v, true)})
 * and Java 19's {@code Double.toString} give, which are Raffaello Giulietti's Schubfach algorithm
 * ("The Schubfach way to render doubles", 2020; its Java rendering is MIT-licensed, as Jackson
 * ships it). The event descriptions of {@code /foxglove/log} were formatted through Jackson, which
 * makes a String per number; this writes the same characters in place.
 *
 * <p>Format: "NaN", "Infinity", "-0.0" and the like; plain for 10^-3 &lt;= |v| &lt; 10^7
 * ("123.45", "0.00123"), else computerised scientific notation ("1.0E7", "4.9E-324"); at least
 * one digit after the point. ShortestDecimalTest compares it with Jackson's on millions of doubles.
 *
 * <p>The algorithm needs 10^-k to 126 bits for the decimal exponents k in use; each is worked out
 * exactly (BigInteger) the first time it is needed and kept for every later call in the process,
 * so only the first double of each order of magnitude allocates. Published through an atomic
 * array, so threads may share them.
 */
final class ShortestDecimal {
    private static final int P = 53;
    private static final int Q_MIN = -1074;
    private static final long C_TINY = 3;
    private static final int K_MIN = -324;
    private static final int K_MAX = 292;
    /** Digits of the normalised significand. */
    private static final int H = 17;
    private static final long C_MIN = 1L << (P - 1);
    private static final int BQ_MASK = (1 << 11) - 1;
    private static final long T_MASK = (1L << (P - 1)) - 1;
    private static final long MASK_63 = (1L << 63) - 1;
    private static final int MASK_28 = (1 << 28) - 1;
    private static final long[] POW10 = powersOfTen();
    /** g1 and g0 of 10^-k by k - K_MIN, once worked out ({@link #g}). */
    private static final AtomicReferenceArray<long[]> G = new AtomicReferenceArray<>(K_MAX - K_MIN + 1);

    private ShortestDecimal() {
    }

    /** Appends {@code v}'s shortest decimal to {@code out}. */
    static void append(StringBuilder out, double v) {
        long bits = Double.doubleToRawLongBits(v);
        long t = bits & T_MASK;
        int bq = (int) (bits >>> (P - 1)) & BQ_MASK;
        if (bq == BQ_MASK) {
            out.append(t != 0 ? "NaN" : bits > 0 ? "Infinity" : "-Infinity");
            return;
        }
        if (bits < 0) {
            out.append('-');
        }
        if (bq != 0) {
            int mq = -Q_MIN + 1 - bq;
            long c = C_MIN | t;
            // An integer below 2^53 needs no search: its digits are its value.
            if (0 < mq && mq < P) {
                long f = c >> mq;
                if (f << mq == c) {
                    chars(out, f, 0);
                    return;
                }
            }
            decimal(out, -mq, c, 0);
        } else if (t != 0) {
            if (t < C_TINY) {
                decimal(out, Q_MIN, 10 * t, -1);
            } else {
                decimal(out, Q_MIN, t, 0);
            }
        } else {
            out.append("0.0");
        }
    }

    /** The shortest decimal in the rounding interval of c 2^q, closest to it on a tie of length (section 9 of the paper). */
    private static void decimal(StringBuilder out, int q, long c, int dk) {
        int odd = (int) c & 0x1;
        long cb = c << 2;
        long cbr = cb + 2;
        long cbl;
        int k;
        if (c != C_MIN || q == Q_MIN) {
            cbl = cb - 2;
            k = flog10pow2(q);
        } else {
            cbl = cb - 1;
            k = flog10threeQuartersPow2(q);
        }
        int h = q + flog2pow10(-k) + 2;
        long[] g = g(k);
        long vb = rop(g[0], g[1], cb << h);
        long vbl = rop(g[0], g[1], cbl << h);
        long vbr = rop(g[0], g[1], cbr << h);
        long s = vb >> 2;
        if (s >= 100) {
            long sp10 = 10 * Math.multiplyHigh(s, 115_292_150_460_684_698L << 4);
            long tp10 = sp10 + 10;
            boolean upin = vbl + odd <= sp10 << 2;
            boolean wpin = (tp10 << 2) + odd <= vbr;
            if (upin != wpin) {
                chars(out, upin ? sp10 : tp10, k);
                return;
            }
        }
        long t = s + 1;
        boolean uin = vbl + odd <= s << 2;
        boolean win = (t << 2) + odd <= vbr;
        if (uin != win) {
            chars(out, uin ? s : t, k + dk);
            return;
        }
        long cmp = vb - ((s + t) << 1);
        chars(out, cmp < 0 || cmp == 0 && (s & 0x1) == 0 ? s : t, k + dk);
    }

    /** Rounds to odd the product of g (g1 2^63 + g0) and cp, shifted right by 127 bits. */
    private static long rop(long g1, long g0, long cp) {
        long x1 = Math.multiplyHigh(g0, cp);
        long y0 = g1 * cp;
        long y1 = Math.multiplyHigh(g1, cp);
        long z = (y0 >>> 1) + x1;
        long vbp = y1 + (z >>> 63);
        return vbp | ((z & MASK_63) + MASK_63) >>> 63;
    }

    /** The digits of f 10^e, f of at most 17 digits: plain or scientific as Java writes a double. */
    private static void chars(StringBuilder out, long f, int e) {
        int len = flog10pow2(Long.SIZE - Long.numberOfLeadingZeros(f));
        if (f >= POW10[len]) {
            len += 1;
        }
        // Now f 10^e = 0.f' 10^(e + len) with f' of 17 digits: split into 1 + 8 + 8.
        f *= POW10[H - len];
        e += len;
        long hm = Math.multiplyHigh(f, 193_428_131_138_340_668L) >>> 20;
        int l = (int) (f - 100_000_000L * hm);
        int h = (int) (hm * 1_441_151_881L >>> 57);
        int m = (int) (hm - 100_000_000 * h);
        if (0 < e && e <= 7) {
            plain(out, h, m, l, e);
        } else if (-3 < e && e <= 0) {
            out.append('0').append('.');
            for (; e < 0; ++e) {
                out.append('0');
            }
            out.append((char) ('0' + h));
            eightDigits(out, m);
            lowDigits(out, l);
        } else {
            out.append((char) ('0' + h)).append('.');
            eightDigits(out, m);
            lowDigits(out, l);
            exponent(out, e - 1);
        }
    }

    /** 0 &lt; e &lt;= 7: e digits before the point. */
    private static void plain(StringBuilder out, int h, int m, int l, int e) {
        out.append((char) ('0' + h));
        int y = y(m);
        int i = 1;
        for (; i < e; ++i) {
            int t = 10 * y;
            out.append((char) ('0' + (t >>> 28)));
            y = t & MASK_28;
        }
        out.append('.');
        for (; i <= 8; ++i) {
            int t = 10 * y;
            out.append((char) ('0' + (t >>> 28)));
            y = t & MASK_28;
        }
        lowDigits(out, l);
    }

    /** The last eight digits unless all zero, then no trailing zero but the one right after the point. */
    private static void lowDigits(StringBuilder out, int l) {
        if (l != 0) {
            eightDigits(out, l);
        }
        int end = out.length();
        while (out.charAt(end - 1) == '0') {
            end--;
        }
        if (out.charAt(end - 1) == '.') {
            end++;
        }
        out.setLength(end);
    }

    /** Eight digits of m &lt; 10^8, left to right, with leading zeros (multiplication only). */
    private static void eightDigits(StringBuilder out, int m) {
        int y = y(m);
        for (int i = 0; i < 8; ++i) {
            int t = 10 * y;
            out.append((char) ('0' + (t >>> 28)));
            y = t & MASK_28;
        }
    }

    /** floor((a + 1) 2^28 / 10^8) - 1: a as a 28-bit binary fraction of 10^8. */
    private static int y(int a) {
        return (int) (Math.multiplyHigh((long) (a + 1) << 28, 193_428_131_138_340_668L) >>> 20) - 1;
    }

    private static void exponent(StringBuilder out, int e) {
        out.append('E');
        if (e < 0) {
            out.append('-');
            e = -e;
        }
        if (e < 10) {
            out.append((char) ('0' + e));
            return;
        }
        if (e >= 100) {
            int d = e * 1_311 >>> 17;
            out.append((char) ('0' + d));
            e -= 100 * d;
        }
        int d = e * 103 >>> 10;
        out.append((char) ('0' + d)).append((char) ('0' + e - 10 * d));
    }

    /** floor(q log10 2). */
    private static int flog10pow2(int q) {
        return (int) (q * 661_971_961_083L >> 41);
    }

    /** floor(log10(3/4 2^q)). */
    private static int flog10threeQuartersPow2(int q) {
        return (int) (q * 661_971_961_083L - 274_743_187_321L >> 41);
    }

    /** floor(e log2 10). */
    private static int flog2pow10(int e) {
        return (int) (e * 913_124_641_741L >> 38);
    }

    /**
     * g1 and g0 of k: with 10^-k = beta 2^r, 2^125 &lt;= beta &lt; 2^126, g = floor(beta) + 1 =
     * g1 2^63 + g0. Worked out exactly on first use; the same two longs whichever thread does it.
     */
    private static long[] g(int k) {
        long[] g = G.get(k - K_MIN);
        if (g == null) {
            int r = flog2pow10(-k) - 125;
            BigInteger numerator = BigInteger.TEN.pow(Math.max(-k, 0)).shiftLeft(Math.max(-r, 0));
            BigInteger denominator = BigInteger.TEN.pow(Math.max(k, 0)).shiftLeft(Math.max(r, 0));
            BigInteger beta = numerator.divide(denominator).add(BigInteger.ONE);
            g = new long[] {beta.shiftRight(63).longValue(), beta.longValue() & MASK_63};
            G.set(k - K_MIN, g);
        }
        return g;
    }

    private static long[] powersOfTen() {
        long[] powers = new long[H + 1];
        powers[0] = 1;
        for (int i = 1; i <= H; i++) {
            powers[i] = 10 * powers[i - 1];
        }
        return powers;
    }
}

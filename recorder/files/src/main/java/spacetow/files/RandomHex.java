package spacetow.files;

import java.util.concurrent.ThreadLocalRandom;

/**
 * Random hexadecimal digits for the names of temporary files and the tokens of lock files. Not
 * from {@code SecureRandom}: seeding it costs a process tens of milliseconds on its first use, and
 * nothing here rests on the digits being secret. A temporary file is created with
 * {@code CREATE_NEW}, so a name taken (or planted) in advance is refused and another one drawn; a
 * lock token also carries the holder's pid, which no two live processes share.
 */
final class RandomHex {
    private RandomHex() {
    }

    /** {@code digits} (1 to 16) lower-case hexadecimal digits, leading zeros kept. */
    static String digits(int digits) {
        String hex = Long.toHexString(ThreadLocalRandom.current().nextLong() | Long.MIN_VALUE);
        return hex.substring(16 - digits);
    }
}

#pragma once
// PairKernel: the particle-pair forces of one step, written for SIMD.
//
// One flat loop over the listed pairs k (no loop per particle): for each
// pair it gathers the two particles' state, brings j through its periodic
// image (x' = R_z x + t, v' = R_z v, w' = R_z w; the identity image gives j's
// own values exactly), builds the ContactKinematics and runs the contact
// pipeline (ContactLaw::evaluateAs), then stores the pair's new history and
// its record (force on i, torques on i and j, flags) in structure-of-arrays
// form. Nothing in the loop branches: the pipeline computes both sides of
// "touching" and selects (ContactLaw.hpp), out-of-reach pairs are computed
// and masked, and every per-pair value is 64-bit, so GCC vectorises the loop
// with gathers and masks (8 pairs per AVX-512 instruction). Without rolling
// and torsion (the paper's model) the loop is branch-free; with them the
// same loop runs, partly scalar.
//
// Records: arrays (contiguous vector stores) for both sides: force, torque
// and flags of i; force and torque of j, already rotated back into j's frame
// (-R^T f, R^T t_j). Both are read in pair order right after the kernel, by
// the block's sums (System.cpp). (An earlier layout wrote j's side as one
// 64-byte line per pair for out-of-order readers; once the j side was summed
// in pair order, the arrays were faster: no interleaving shuffles.)
//
// What a pair stores does not depend on which other pairs are in the same
// call, so any split of [0, size) between threads gives the same records;
// System sums them per particle in a fixed order.
#include "demcore/contact/ContactLaw.hpp"
#include "demcore/geometry/Image.hpp"
#include "demcore/neighbours/PairTable.hpp"
#include "rheologyCore.H"
#include <cmath>
#include <algorithm>
#include <cstdint>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif
#include <vector>

namespace demcore
{

//- What the kernel writes per pair (zero for a pair that does not interact)
struct PairRecords
{
    std::vector<double> fx, fy, fz;    //!< force on i (j gets its negative)
    std::vector<double> tix, tiy, tiz; //!< torque on i
    std::vector<std::int64_t> flags;   //!< bit 0: interacting, bit 1: bridge
    std::vector<double> fjx, fjy, fjz; //!< force on j, in j's frame (-R^T f)
    std::vector<double> tjx, tjy, tjz; //!< torque on j, in j's frame

    std::size_t size() const { return flags.size(); }
    //- n records, all zero (when there is no room for n: roomAhead(n),
    //  touched, as PairTable::reserveAhead: a list a little longer at a later
    //  build then neither reallocates nor faults pages in)
    void reset(std::size_t n)
    {
        const auto arrays = {&fx, &fy, &fz, &tix, &tiy, &tiz, &fjx, &fjy, &fjz, &tjx, &tjy, &tjz};
        if (flags.capacity() < n)
        {
            const std::size_t room = roomAhead(n);
            for (auto* a : arrays) reserveTouched(*a, room);
            reserveTouched(flags, room);
        }
        for (auto* a : arrays) a->assign(n, 0.0);
        flags.assign(n, 0);
    }
    Vec3 force(std::size_t k) const { return {fx[k], fy[k], fz[k]}; }
    Vec3 torqueI(std::size_t k) const { return {tix[k], tiy[k], tiz[k]}; }
    //- Force and torque on j, in j's own frame
    Vec3 forceOnJ(std::size_t k) const { return {fjx[k], fjy[k], fjz[k]}; }
    Vec3 torqueOnJ(std::size_t k) const { return {tjx[k], tjy[k], tjz[k]}; }
};

//- The periodic images: rotation as arrays (gathered by image index in the
//  kernel), translation as vectors (staged by image index)
struct ImageTable
{
    std::vector<double> c, s;
    std::vector<Vec3> shift; //!< t as vectors (staged like the particles' vectors)
    bool rotating = false; //!< some image rotates (the wedge); else translations only (the box)

    explicit ImageTable(const std::vector<Image>& images = {})
    {
        for (const Image& m : images)
        {
            c.push_back(m.c); s.push_back(m.s);
            shift.push_back(m.t);
            rotating = rotating || !m.pureTranslation();
        }
    }
};

//- Particle state read by the kernel
struct PairKernelInput
{
    const Vec3* x;
    const Vec3* v;
    const Vec3* w;
    const double* radius;
    double dt;
};

//- Copy the vectors a[idx[l]], l < n, into three component arrays. With
//  AVX-512 eight at a time: eight masked 256-bit loads (x, y, z; the fourth
//  lane masked off, so nothing past an element is read) transposed into
//  three registers, 19 instructions where GCC's element-by-element gather
//  takes about 48 (it does not see that x, y, z lie side by side).
inline void stageVec3(const Vec3* a, const std::int64_t* idx, std::size_t n, double* ox, double* oy, double* oz)
{
    std::size_t l = 0;
#if defined(__AVX512F__) && defined(__AVX512VL__)
    const __m512i pickXY = _mm512_set_epi64(13, 9, 5, 1, 12, 8, 4, 0);
    const __m512i pickZ = _mm512_set_epi64(15, 11, 7, 3, 14, 10, 6, 2);
    const double* base = &a[0].x;
    for (; l + 8 <= n; l += 8)
    {
        __m256d r[8];
        for (int q = 0; q < 8; ++q) r[q] = _mm256_maskz_loadu_pd(0x7, base + 3*idx[l + q]);
        // (the maskz forms: the plain ones start from an undefined register,
        // which GCC 12 reports as maybe-uninitialized)
        const __m512d r01 = _mm512_maskz_insertf64x4(0xFF, _mm512_maskz_insertf64x4(0xFF, _mm512_setzero_pd(), r[0], 0), r[1], 1);
        const __m512d r23 = _mm512_maskz_insertf64x4(0xFF, _mm512_maskz_insertf64x4(0xFF, _mm512_setzero_pd(), r[2], 0), r[3], 1);
        const __m512d r45 = _mm512_maskz_insertf64x4(0xFF, _mm512_maskz_insertf64x4(0xFF, _mm512_setzero_pd(), r[4], 0), r[5], 1);
        const __m512d r67 = _mm512_maskz_insertf64x4(0xFF, _mm512_maskz_insertf64x4(0xFF, _mm512_setzero_pd(), r[6], 0), r[7], 1);
        const __m512d xy0 = _mm512_permutex2var_pd(r01, pickXY, r23); // x0..x3 y0..y3
        const __m512d xy1 = _mm512_permutex2var_pd(r45, pickXY, r67); // x4..x7 y4..y7
        const __m512d z0 = _mm512_permutex2var_pd(r01, pickZ, r23);   // z0..z3 -
        const __m512d z1 = _mm512_permutex2var_pd(r45, pickZ, r67);   // z4..z7 -
        _mm512_storeu_pd(ox + l, _mm512_maskz_shuffle_f64x2(0xFF, xy0, xy1, 0x44));
        _mm512_storeu_pd(oy + l, _mm512_maskz_shuffle_f64x2(0xFF, xy0, xy1, 0xEE));
        _mm512_storeu_pd(oz + l, _mm512_maskz_shuffle_f64x2(0xFF, z0, z1, 0x44));
    }
#endif
    for (; l < n; ++l)
    {
        const Vec3& e = a[idx[l]];
        ox[l] = e.x; oy[l] = e.y; oz[l] = e.z;
    }
}

//- Evaluate pairs [begin, end): update their histories, write their records.
//  law is taken by value: a private copy the compiler can keep in registers
//  (no store of the loop can alias it). Rotating: the images may rotate
//  (false: translations only, and the rotation is left out of the loop).
template<bool Tangential, bool RollTorsion, bool Bridge, bool Rotating>
void evaluatePairs(const ContactLaw law, const PairKernelInput in, const ImageTable& images,
                   PairTable& pairs, PairRecords& out, std::size_t begin, std::size_t end)
{
    const double range = law.interactionRange();
    const double dt = in.dt;
    const Vec3* x = in.x;
    const Vec3* v = in.v;
    const Vec3* w = in.w;
    const double* R = in.radius;
    const double* imC = images.c.data();
    const double* imS = images.s.data();
    const std::int64_t* I = pairs.i.data();
    const std::int64_t* J = pairs.j.data();
    const std::int64_t* M = pairs.image.data();
    double* slideX = pairs.slideX.data();
    double* slideY = pairs.slideY.data();
    double* slideZ = pairs.slideZ.data();
    double* rollX = pairs.rollX.data();
    double* rollY = pairs.rollY.data();
    double* rollZ = pairs.rollZ.data();
    double* twist = pairs.twist.data();
    std::int64_t* bridge = pairs.bridge.data();
    double* fx = out.fx.data();
    double* fy = out.fy.data();
    double* fz = out.fz.data();
    double* tix = out.tix.data();
    double* tiy = out.tiy.data();
    double* tiz = out.tiz.data();
    std::int64_t* flags = out.flags.data();
    double* fjxOut = out.fjx.data();
    double* fjyOut = out.fjy.data();
    double* fjzOut = out.fjz.data();
    double* tjxOut = out.tjx.data();
    double* tjyOut = out.tjy.data();
    double* tjzOut = out.tjz.data();

    // Per chunk of pairs: the particles' vectors staged into component
    // arrays (stageVec3), then one vectorised loop over the chunk.
    constexpr std::size_t chunk = 128;
    alignas(64) double xix[chunk], xiy[chunk], xiz[chunk], vix[chunk], viy[chunk], viz[chunk];
    alignas(64) double wix[chunk], wiy[chunk], wiz[chunk], xjx[chunk], xjy[chunk], xjz[chunk];
    alignas(64) double vjx[chunk], vjy[chunk], vjz[chunk], wjx[chunk], wjy[chunk], wjz[chunk];
    alignas(64) double shx[chunk], shy[chunk], shz[chunk];
    for (std::size_t k0 = begin; k0 < end; k0 += chunk)
    {
    const std::size_t nk = std::min(chunk, end - k0);
    stageVec3(x, I + k0, nk, xix, xiy, xiz);
    stageVec3(v, I + k0, nk, vix, viy, viz);
    stageVec3(w, I + k0, nk, wix, wiy, wiz);
    stageVec3(x, J + k0, nk, xjx, xjy, xjz);
    stageVec3(v, J + k0, nk, vjx, vjy, vjz);
    stageVec3(w, J + k0, nk, wjx, wjy, wjz);
    stageVec3(images.shift.data(), M + k0, nk, shx, shy, shz);
    #pragma GCC ivdep
    for (std::size_t l = 0; l < nk; ++l)
    {
        const std::size_t k = k0 + l;
        const std::int64_t i = I[k], j = J[k], m = M[k];
        // j through its image
        const double c = Rotating ? imC[m] : 1.0, s = Rotating ? imS[m] : 0.0;
        Vec3 xj{xjx[l] + shx[l], xjy[l] + shy[l], xjz[l] + shz[l]};
        Vec3 vj{vjx[l], vjy[l], vjz[l]}, wj{wjx[l], wjy[l], wjz[l]};
        if constexpr (Rotating)
        {
            xj = Vec3{c*xjx[l] - s*xjy[l] + shx[l], s*xjx[l] + c*xjy[l] + shy[l], xjz[l] + shz[l]};
            vj = Vec3{c*vjx[l] - s*vjy[l], s*vjx[l] + c*vjy[l], vjz[l]};
            wj = Vec3{c*wjx[l] - s*wjy[l], s*wjx[l] + c*wjy[l], wjz[l]};
        }
        const Vec3 xi{xix[l], xiy[l], xiz[l]}, vi{vix[l], viy[l], viz[l]}, wi{wix[l], wiy[l], wiz[l]};
        const double Ri = R[i], Rj = R[j];

        const Vec3 d = xi - xj;
        const double sumR = Ri + Rj;
        const double reach = sumR + range;
        const double dist2 = norm2(d);
        ContactHistory h;
        h.slide = Vec3{slideX[k], slideY[k], slideZ[k]};
        if constexpr (RollTorsion)
        {
            h.roll = Vec3{rollX[k], rollY[k], rollZ[k]};
            h.twist = twist[k];
        }
        h.bridge = bridge[k];
        // acts: within reach, and (with bridges) touching or bridged: a
        // bridge forms only on contact. Out of reach the contact, spring and
        // bridge are over. (& on bools: no short-circuit branch.)
        const bool inReach = dist2 < reach*reach;
        const bool apartUnbridged = Bridge ? ((h.bridge == 0) & (dist2 > sumR*sumR)) : false;
        const bool acts = inReach & !apartUnbridged;

        ContactKinematics ck;
        const double dist = std::sqrt(dist2);
        ck.n = (1.0/dist)*d;
        ck.overlap = sumR - dist;
        ck.leverI = Ri - 0.5*ck.overlap;
        ck.leverJ = Rj - 0.5*ck.overlap;
        ck.vRel = vi - vj - cross(ck.leverI*wi + ck.leverJ*wj, ck.n);
        ck.vn = dot(ck.vRel, ck.n);
        ck.vt = ck.vRel - ck.vn*ck.n;
        ck.dt = dt;
        if constexpr (Bridge) ck.rBridge = granular::rheology::effectiveRadius(Ri, Rj); // WillettBridge.hpp
        if constexpr (RollTorsion)
        {
            ck.omegaRel = wi - wj;
            ck.rRoll = Ri*Rj/sumR;
        }
        const ContactForce f = law.evaluateAs<Tangential, RollTorsion, Bridge>(ck, h);

        slideX[k] = acts ? h.slide.x : 0.0;
        slideY[k] = acts ? h.slide.y : 0.0;
        slideZ[k] = acts ? h.slide.z : 0.0;
        if constexpr (RollTorsion)
        {
            rollX[k] = acts ? h.roll.x : 0.0;
            rollY[k] = acts ? h.roll.y : 0.0;
            rollZ[k] = acts ? h.roll.z : 0.0;
            twist[k] = acts ? h.twist : 0.0;
        }
        bridge[k] = acts ? h.bridge : 0;
        fx[k] = acts ? f.force.x : 0.0;
        fy[k] = acts ? f.force.y : 0.0;
        fz[k] = acts ? f.force.z : 0.0;
        tix[k] = acts ? f.torqueI.x : 0.0;
        tiy[k] = acts ? f.torqueI.y : 0.0;
        tiz[k] = acts ? f.torqueI.z : 0.0;
        flags[k] = acts ? std::int64_t(f.interacting) | (std::int64_t(f.bridge) << 1) : 0;
        // j's side, rotated back through the image: -R^T f and R^T t_j
        const double fjx = acts ? f.force.x : 0.0, fjy = acts ? f.force.y : 0.0;
        const double tjx = acts ? f.torqueJ.x : 0.0, tjy = acts ? f.torqueJ.y : 0.0;
        fjxOut[k] = Rotating ? -(c*fjx + s*fjy) : -fjx;
        fjyOut[k] = Rotating ? -(c*fjy - s*fjx) : -fjy;
        fjzOut[k] = acts ? -f.force.z : 0.0;
        tjxOut[k] = Rotating ? c*tjx + s*tjy : tjx;
        tjyOut[k] = Rotating ? c*tjy - s*tjx : tjy;
        tjzOut[k] = acts ? f.torqueJ.z : 0.0;
    }
    }
}

} // namespace demcore

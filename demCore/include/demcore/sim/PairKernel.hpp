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
// Records: the side of i as arrays (force, torque, flags: contiguous vector
// stores, read in order by the sum over i's pairs); the side of j as one
// 64-byte line per pair, already rotated back into j's frame (-R^T f, R^T t_j,
// two zero pads: a group of 8 doubles is the interleaved store GCC
// vectorises), because the sum over j's pairs visits them out of order and
// one line costs one cache miss where six arrays cost six.
//
// What a pair stores does not depend on which other pairs are in the same
// call, so any split of [0, size) between threads gives the same records;
// System sums them per particle in a fixed order.
#include "demcore/contact/ContactLaw.hpp"
#include "demcore/geometry/Image.hpp"
#include "demcore/neighbours/PairTable.hpp"
#include "rheologyCore.H"
#include <cmath>
#include <cstdint>
#include <new>
#include <vector>

namespace demcore
{

//- Allocator of 64-byte aligned memory (one record line per cache line)
template<class T>
struct CacheLineAllocator
{
    using value_type = T;
    CacheLineAllocator() = default;
    template<class U> CacheLineAllocator(const CacheLineAllocator<U>&) {}
    T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n*sizeof(T), std::align_val_t(64))); }
    void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(64)); }
    template<class U> bool operator==(const CacheLineAllocator<U>&) const { return true; }
    template<class U> bool operator!=(const CacheLineAllocator<U>&) const { return false; }
};

//- What the kernel writes per pair (zero for a pair that does not interact)
struct PairRecords
{
    static constexpr std::size_t lineSize = 8; //!< doubles per j-side line
    std::vector<double> fx, fy, fz;    //!< force on i (j gets its negative)
    std::vector<double> tix, tiy, tiz; //!< torque on i
    std::vector<std::int64_t> flags;   //!< bit 0: interacting, bit 1: bridge
    //- j side, per pair: force and torque on j in j's frame, 2 zero pads
    std::vector<double, CacheLineAllocator<double>> jSide;

    std::size_t size() const { return flags.size(); }
    //- n records, all zero
    void reset(std::size_t n)
    {
        for (auto* a : {&fx, &fy, &fz, &tix, &tiy, &tiz}) a->assign(n, 0.0);
        flags.assign(n, 0);
        jSide.assign(lineSize*n, 0.0);
    }
    Vec3 force(std::size_t k) const { return {fx[k], fy[k], fz[k]}; }
    Vec3 torqueI(std::size_t k) const { return {tix[k], tiy[k], tiz[k]}; }
    //- Force and torque on j, in j's own frame
    Vec3 forceOnJ(std::size_t k) const { const double* l = &jSide[lineSize*k]; return {l[0], l[1], l[2]}; }
    Vec3 torqueOnJ(std::size_t k) const { const double* l = &jSide[lineSize*k]; return {l[3], l[4], l[5]}; }
};

//- The periodic images as arrays (gathered by image index in the kernel)
struct ImageTable
{
    std::vector<double> c, s, tx, ty, tz;
    bool rotating = false; //!< some image rotates (the wedge); else translations only (the box)

    explicit ImageTable(const std::vector<Image>& images = {})
    {
        for (const Image& m : images)
        {
            c.push_back(m.c); s.push_back(m.s);
            tx.push_back(m.t.x); ty.push_back(m.t.y); tz.push_back(m.t.z);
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
    const double* imTx = images.tx.data();
    const double* imTy = images.ty.data();
    const double* imTz = images.tz.data();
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
    double* jSide = out.jSide.data();

    #pragma GCC ivdep
    for (std::size_t k = begin; k < end; ++k)
    {
        const std::int64_t i = I[k], j = J[k], m = M[k];
        // j through its image (component loads: no aggregate copies, which
        // the vectoriser refuses)
        const double c = Rotating ? imC[m] : 1.0, s = Rotating ? imS[m] : 0.0;
        const double xjx = x[j].x, xjy = x[j].y, vjx = v[j].x, vjy = v[j].y, wjx = w[j].x, wjy = w[j].y;
        Vec3 xj{xjx + imTx[m], xjy + imTy[m], x[j].z + imTz[m]};
        Vec3 vj{vjx, vjy, v[j].z}, wj{wjx, wjy, w[j].z};
        if constexpr (Rotating)
        {
            xj = Vec3{c*xjx - s*xjy + imTx[m], s*xjx + c*xjy + imTy[m], x[j].z + imTz[m]};
            vj = Vec3{c*vjx - s*vjy, s*vjx + c*vjy, v[j].z};
            wj = Vec3{c*wjx - s*wjy, s*wjx + c*wjy, w[j].z};
        }
        const Vec3 xi{x[i].x, x[i].y, x[i].z}, vi{v[i].x, v[i].y, v[i].z}, wi{w[i].x, w[i].y, w[i].z};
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
        double* line = jSide + PairRecords::lineSize*k;
        line[0] = Rotating ? -(c*fjx + s*fjy) : -fjx;
        line[1] = Rotating ? -(c*fjy - s*fjx) : -fjy;
        line[2] = acts ? -f.force.z : 0.0;
        line[3] = Rotating ? c*tjx + s*tjy : tjx;
        line[4] = Rotating ? c*tjy - s*tjx : tjy;
        line[5] = acts ? f.torqueJ.z : 0.0;
        line[6] = 0.0;
        line[7] = 0.0;
    }
}

} // namespace demcore
